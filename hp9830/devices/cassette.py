"""The 9830A's built-in cassette drive and its tape images.

Image format (the GO9800 ``.tape`` file)
----------------------------------------
The file is the drive's stream of cells, one big-endian 16-bit value each: the low
byte is the byte on the tape, bit 8 marks a *control* byte (the drive stops on those
when it searches).  Nothing else is in the file: it grows as the machine writes.

File structure (as the firmware writes it)
------------------------------------------
MARK writes, from the start of the tape, a leader of ``LEADER_CELLS`` zero cells and
then each file: the control byte ``FILE_MARK``, a header of 13 words and room for the
marked number of words.  Words are stored low byte first.  The header words are:

    0 file number   1 words used   2 file type   3 words marked (size)
    4 first line    5 last line    6 secure flag 7-11 bookkeeping of the machine
    12 checksum: the sum of words 0-11 modulo 2**16

The body follows the header: the words used, then their checksum (sum modulo
2**16).  A file takes ``FILE_OVERHEAD_CELLS + 3 * size`` cells on the tape (the
marked words and the gaps around them).  ``MARK n,size`` marks n+1 files; the last
one marked closes the marked part of the tape.

File types, as TLIST prints them: 0 null (marked, never stored), 1 binary program,
2 data, 3 program, 4 special function keys (STORE KEY writes type 4; a binary program
file is type 1, its words the binary program itself).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from hp9830.outfiles import write_atomic

CONTROL = 0x100
FILE_MARK = 0x13C
LEADER_CELLS = 515
FILE_OVERHEAD_CELLS = 108
HEADER_WORDS = 12
#: an unused cassette as GO9800 supplies it: a short leader and one file mark
BLANK_LEADER = 8
BLANK_TRAILER = 41

NULL_FILE, BINARY_FILE, DATA_FILE, PROGRAM_FILE, KEY_FILE = 0, 1, 2, 3, 4
TYPE_NAMES = {NULL_FILE: "null", KEY_FILE: "key", DATA_FILE: "data",
              PROGRAM_FILE: "program", BINARY_FILE: "binary program"}

#: header words 7-11 as the firmware's MARK leaves them: typed at the keyboard of a
#: freshly started machine, and run in a program (the firmware itself ignores them)
MARK_BOOKKEEPING = (0x0000, 0x0000, 0x3BFF, 0x0000, 0x068E)
PROGRAM_MARK_BOOKKEEPING = (0x0000,) * 5


class TapeError(Exception):
    """A tape image that cannot be used (not a tape, truncated, damaged)."""


class CassetteError(Exception):
    """A cassette operation the firmware refuses; ``code`` is its ERROR number."""

    def __init__(self, code: int, why: str = "") -> None:
        super().__init__(code, why)
        self.code = code
        self.why = why


def checksum(words) -> int:
    return sum(words) & 0xFFFF


@dataclass
class FileHeader:
    number: int
    used: int
    type: int
    size: int
    first_line: int = 0
    last_line: int = 0
    secure: int = 0
    bookkeeping: tuple[int, ...] = MARK_BOOKKEEPING

    def words(self) -> list[int]:
        return [self.number, self.used, self.type, self.size, self.first_line,
                self.last_line, self.secure, *self.bookkeeping]

    def tlist_row(self) -> str:
        """The row TLIST prints for this file (each field a blank and the number in 5 columns)."""
        fields = (self.number, self.type, self.size, self.used, self.first_line,
                  self.last_line, self.secure)
        return "".join(f" {n}".ljust(5) for n in fields)


@dataclass
class TapeFile:
    """One marked file as it stands on the tape: where it starts, its header, its words."""
    start: int                       # cell index of its FILE_MARK
    header: FileHeader
    words: list[int] = field(default_factory=list)
    damaged: bool = False            # its words do not add up to their checksum


class TapeImage:
    """The cells of one cassette, with the firmware's file structure read from them."""

    def __init__(self, cells: list[int] | None = None) -> None:
        self.cells: list[int] = list(cells) if cells is not None else blank_cells()

    # -- the image file --------------------------------------------------------------------
    @classmethod
    def from_bytes(cls, data: bytes, name: str = "tape") -> "TapeImage":
        if len(data) % 2:
            raise TapeError(f"{name}: not a cassette image (odd length, {len(data)} bytes)")
        if not data:
            raise TapeError(f"{name}: not a cassette image (empty file)")
        cells = [(data[i] << 8) | data[i + 1] for i in range(0, len(data), 2)]
        # the drive reads a cell's low 9 bits; a few images carry stray high bits (the
        # firmware never sees them), but a file of something else is mostly such cells
        if sum(c > 0x1FF for c in cells) * 20 > len(cells):
            raise TapeError(f"{name}: not a cassette image (its cells are not 9-bit tape bytes)")
        image = cls(cells)
        image.files(name)          # checks the structure (truncation, checksums)
        return image

    @classmethod
    def read(cls, path: Path | str) -> "TapeImage":
        path = Path(path)
        try:
            data = path.read_bytes()
        except OSError as err:
            raise TapeError(f"cannot read {path}: {err.strerror}") from err
        return cls.from_bytes(data, str(path))

    def to_bytes(self) -> bytes:
        out = bytearray()
        for c in self.cells:
            out += bytes(((c >> 8) & 0xFF, c & 0xFF))
        return bytes(out)

    def write(self, path: Path | str) -> None:
        """Write the image atomically (a temporary file renamed over the old one)."""
        write_atomic(Path(path), self.to_bytes())

    # -- words on the tape ----------------------------------------------------------------------
    def word_at(self, cell: int) -> int:
        return (self.cells[cell] & 0xFF) | ((self.cells[cell + 1] & 0xFF) << 8)

    def put_word(self, cell: int, word: int) -> None:
        self._grow(cell + 2)
        self.cells[cell] = word & 0xFF
        self.cells[cell + 1] = (word >> 8) & 0xFF

    def _grow(self, length: int) -> None:
        if len(self.cells) < length:
            self.cells.extend([0] * (length - len(self.cells)))

    def files(self, name: str = "tape") -> list[TapeFile]:
        """Every marked file, in tape order; a damaged file is a TapeError."""
        out: list[TapeFile] = []
        cells = self.cells
        i = 0
        while i < len(cells):
            if cells[i] & 0x1FF != FILE_MARK:
                i += 1
                continue
            head_end = i + 1 + 2 * (HEADER_WORDS + 1)
            if head_end > len(cells):
                if all(c == 0 for c in cells[i + 1:]):
                    # a mark at the very end of the image: blank tape after it, read as zeros
                    out.append(TapeFile(i, FileHeader(0, 0, NULL_FILE, 0, bookkeeping=(0,) * 5)))
                    break
                raise TapeError(f"{name}: truncated in the header of the file at cell {i}")
            hw = [self.word_at(i + 1 + 2 * k) for k in range(HEADER_WORDS + 1)]
            if checksum(hw[:HEADER_WORDS]) != hw[HEADER_WORDS]:
                raise TapeError(f"{name}: header checksum wrong for the file at cell {i} (ERROR 59)")
            header = FileHeader(*hw[:7], bookkeeping=tuple(hw[7:HEADER_WORDS]))
            body_end = head_end + 2 * (header.used + 1)
            if header.used and body_end > len(cells):
                raise TapeError(f"{name}: file {header.number} is truncated")
            words: list[int] = []
            damaged = False
            if header.used:
                words = [self.word_at(head_end + 2 * k) for k in range(header.used + 1)]
                damaged = checksum(words[:-1]) != words[-1]
                words = words[:-1]
            out.append(TapeFile(i, header, words, damaged))
            i = head_end
        return out

    # -- writing files ------------------------------------------------------------------------
    def mark(self, first_number: int, count: int, size: int, at_cell: int | None = None,
             bookkeeping: tuple[int, ...] = MARK_BOOKKEEPING) -> None:
        """MARK: ``count`` files of ``size`` words numbered from ``first_number``, written
        from ``at_cell`` (the start of the tape: after the leader); what followed is lost."""
        start = LEADER_CELLS if at_cell is None else at_cell
        del self.cells[start:]
        self._grow(start)
        if at_cell is None:
            self.cells[:start] = [0] * start
        pos = start
        for k in range(count):
            header = FileHeader(first_number + k, 0, NULL_FILE, size, bookkeeping=bookkeeping)
            self._write_header(pos, header)
            pos += FILE_OVERHEAD_CELLS + 3 * size
            self._grow(pos)

    def _write_header(self, cell: int, header: FileHeader) -> None:
        self._grow(cell + 1)
        self.cells[cell] = FILE_MARK
        hw = header.words()
        for k, w in enumerate(hw + [checksum(hw)]):
            self.put_word(cell + 1 + 2 * k, w)

    def store(self, tape_file: TapeFile, header: FileHeader, words: list[int]) -> None:
        """Write a file's header and body in place (the marked room stays as it was)."""
        self._write_header(tape_file.start, header)
        body = tape_file.start + 1 + 2 * (HEADER_WORDS + 1)
        for k, w in enumerate(list(words) + [checksum(words)]):
            self.put_word(body + 2 * k, w)


def blank_cells() -> list[int]:
    """A cassette never written: a short leader, one file mark, blank tape."""
    return [0] * BLANK_LEADER + [FILE_MARK] + [0] * BLANK_TRAILER


#: the time a REWIND or FIND run by a program needs before the next tape statement (a
#: WAIT 3000 was enough in firmware probe tape/data_files/d7; shorter waits not measured)
MOTION_MS = 3000.0


class CassetteDrive:
    """The drive with a cassette in it: the tape, where it stands, and the file operations.

    ``position`` is the index (in tape order) of the file the head is at; a cassette goes
    in standing at its first file mark.  ``at_start`` is the head at the very start of the
    tape (after REWIND): MARK then writes the leader first.  ``at_clear_leader``: a search
    ran off the end of the tape; every operation but REWIND is ERROR 58 until then.
    ``changed`` tells whether anything was written since the cassette went in.
    """

    def __init__(self, image: TapeImage | None = None) -> None:
        self.image = image
        self.position = 0
        self.at_start = False
        self.at_clear_leader = False
        self.changed = False
        #: a REWIND or FIND a program ran: the motion and the clock (ms) it began at
        self.pending: tuple[Callable[[], None], float] | None = None

    def begin(self, motion: Callable[[], None], now: float) -> None:
        """A REWIND or FIND run by a program only starts the tape moving."""
        self.pending = (motion, now)

    def settle(self, now: float | None) -> None:
        """Before the next tape statement: a motion a program began has finished when
        ``MOTION_MS`` have passed since (``now`` None: typed at the keyboard, after the
        program halted); else the statement cuts it short and the head stays where it
        was (firmware probes tape/data_files/d4-d7: ``REWIND`` then ``TLIST`` lists from
        where the tape stood, ``FIND 0`` then ``TLIST`` too; with ``WAIT 3000`` between
        REWIND and TLIST all the files are listed)."""
        if self.pending is None:
            return
        motion, started = self.pending
        self.pending = None
        if now is None or now - started >= MOTION_MS:
            motion()

    def _tape(self) -> TapeImage:
        if self.image is None:
            raise CassetteError(58, "no cassette in the drive")
        if self.at_clear_leader:
            raise CassetteError(58, "the tape stands at its clear leader: REWIND it")
        return self.image

    def rewind(self) -> None:
        if self.image is None:
            raise CassetteError(58, "no cassette in the drive")
        self.position = 0
        self.at_start = True
        self.at_clear_leader = False

    def files(self) -> list[TapeFile]:
        try:
            return self._tape().files()
        except TapeError as err:
            raise CassetteError(59, str(err)) from err

    def find(self, number: int, move: bool = True) -> TapeFile:
        """FIND n: the head moves to file n (ERROR 58: clear leader, n is not on the tape,
        or the head stands past the last file marked: the firmware reads on into the
        clear leader there, ``tests/tape/link``); ``move`` False: the checks alone."""
        files = self.files()
        if files and self.position >= len(files):
            self.at_clear_leader = True
            raise CassetteError(58, "the tape stands past its last file: REWIND it")
        for index, f in enumerate(files):
            if f.header.number == number:
                if move:
                    self.position = index
                    self.at_start = False
                return f
        self.at_clear_leader = True
        raise CassetteError(58, f"file {number} is not on the tape")

    def from_position(self) -> list[TapeFile]:
        """The files from where the tape stands (TLIST lists those)."""
        return self.files()[self.position:]

    def tlist(self, to_the_end: bool = False) -> list[str]:
        """TLIST: the files from where the tape stands (ERROR 58 past the last one).  Run
        by a program it leaves the head past the last file, so that the next tape
        statement is ERROR 58 (firmware probes tape/data_files/d3, d5); typed at the
        keyboard at the last file (a LOAD after it finds its file: tests/tape t1_read)."""
        files = self.files()
        if self.at_clear_leader or files and self.position >= len(files):
            self.at_clear_leader = True
            raise CassetteError(58, "the tape stands past its last file: REWIND it")
        rows = [f.header.tlist_row() for f in self.from_position()]
        self.position = len(files) if to_the_end else max(0, len(files) - 1)
        self.at_start = False
        return rows

    def mark(self, count: int, size: int, bookkeeping: tuple[int, ...] = MARK_BOOKKEEPING) -> None:
        """MARK count,size from where the tape stands: count+1 files, numbered on from the
        file the head is at (from 0 at the start of the tape, after a leader); the head
        ends at the last of them."""
        tape = self._tape()
        if size < 1 or count < 1:
            raise CassetteError(60, "improper file size")
        files = tape.files()
        if self.at_start or not files and not any(c & 0x1FF == FILE_MARK for c in tape.cells):
            tape.mark(0, count + 1, size, bookkeeping=bookkeeping)
        elif files and self.position < len(files):
            at = files[self.position]
            tape.mark(at.header.number, count + 1, size, at_cell=at.start, bookkeeping=bookkeeping)
        else:
            first = next(i for i, c in enumerate(tape.cells) if c & 0x1FF == FILE_MARK) if not files \
                else files[-1].start
            number = files[-1].header.number if files else 0
            tape.mark(number, count + 1, size, at_cell=first, bookkeeping=bookkeeping)
        # the head stands at the last mark written (what followed it is lost): a second
        # MARK numbers its files on from there (firmware probe tape/data_files/d3: MARK
        # 4,60 then MARK 2,25 gives files 0-3 of 60 words, 4-5 of 25, the last mark 6)
        self.position = max(0, len(tape.files()) - 1)
        self.at_start = False
        self.changed = True

    def read(self, number: int, wanted_type: int | tuple[int, ...]) -> TapeFile:
        """The file's words; the head ends past it.  A file of another type, or one never
        stored, is ERROR 62 (LOAD, LOAD KEY and LOAD BIN of a null file, ``tests/tape``)."""
        f = self.find(number)
        self.position += 1
        if f.damaged:
            raise CassetteError(59, f"file {number}: its checksum is wrong")
        types = wanted_type if isinstance(wanted_type, tuple) else (wanted_type,)
        if f.header.type not in types:
            raise CassetteError(62,
                                f"file {number} is a {TYPE_NAMES.get(f.header.type, 'unknown')} file")
        return f

    def write(self, number: int, file_type: int, words: list[int], first_line: int = 0,
              last_line: int = 0, secure: int = 0) -> None:
        """Store words as file n (ERROR 60 if they do not fit); the head ends past it."""
        f = self.find(number)
        self.position += 1
        if len(words) > f.header.size:
            raise CassetteError(60, f"file {number} holds {f.header.size} words, {len(words)} needed")
        header = FileHeader(number, len(words), file_type, f.header.size, first_line, last_line,
                            secure, f.header.bookkeeping)
        self._tape().store(f, header, words)
        self.changed = True


def drive_with(path: Path) -> CassetteDrive:
    """The drive with the cassette image at ``path`` in it (a blank cassette if there is
    no such file yet); TapeError if the file is not a good tape image."""
    return CassetteDrive(TapeImage.read(path) if path.exists() else TapeImage())
