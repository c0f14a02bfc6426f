"""Output files are written whole or not at all: a temporary name first, then a rename."""
from __future__ import annotations

import itertools
import os
from pathlib import Path

#: temporary names are unique within the process by this count, across processes by
#: the process id, and ``O_EXCL`` refuses any name already there
_serial = itertools.count()


def write_atomic(path: Path, data: bytes | str) -> None:
    """Write ``data`` (text is UTF-8 with '\\n' line ends) to ``path`` atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    while True:
        tmp = path.parent / f".{path.name}.{os.getpid()}.{next(_serial)}.tmp"
        try:        # made with the umask's mode, as an ordinary file is
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
            break
        except FileExistsError:
            continue
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def figure_png(fig, dpi: float, colours: int = 256) -> bytes:
    """A matplotlib figure as PNG bytes: drawn once by Agg, reduced to a palette of
    ``colours`` (antialiased lines need few more) and encoded by Pillow.

    The bytes depend on the pixels alone: no software version, date or path is written,
    unlike ``savefig``'s default metadata.
    """
    from PIL import Image

    fig.set_dpi(dpi)
    fig.canvas.draw()
    rgb = Image.frombuffer("RGBA", fig.canvas.get_width_height(),
                           fig.canvas.buffer_rgba(), "raw", "RGBA", 0, 1).convert("RGB")
    img = rgb.quantize(colours, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
    return png_file(img, compress_level=6)


def png_file(img, **options) -> bytes:
    """A pillow image as the bytes of a PNG file.

    The format comes from a file name, with which pillow loads its PNG plugin alone
    (given as ``format``, it loads the BMP, GIF, JPEG and PPM plugins too, each time a
    program starts)."""
    import io

    buf = io.BytesIO()
    buf.name = "picture.png"
    img.save(buf, **options)
    return buf.getvalue()
