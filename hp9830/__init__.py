"""hp9830: a faithful emulator of HP 9830A BASIC, and the archive of a thesis's programs.

``hp9830.run(source, inputs=[...])`` runs a program and returns a ``Result`` (printer
text, display states, entry errors, plot, error); ``hp9830.Session()`` is a live machine
to type at (``start``, ``enter``, ``stop``, ``wait_idle``, the devices).  The interpreter
is loaded on first use, so the ports and the CSMP simulation start without it.
"""
from __future__ import annotations

__all__ = ["run", "Result", "Session"]


def __getattr__(name: str):
    if name == "Session":
        from .console.session import Session
        return Session
    if name in __all__:
        from . import runner
        return getattr(runner, name)
    raise AttributeError(f"module 'hp9830' has no attribute {name!r}")
