"""The special function keys f0-f9: typing aids that the operator defines.

On the 9830A a key is defined by pressing FETCH, then the key, typing its text and
END OF LINE; pressing the key afterwards types that text.  The terminal's F1-F10 are
f0-f9.
"""
from __future__ import annotations

from dataclasses import dataclass, field

COUNT = 10


@dataclass
class FunctionKeys:
    definitions: dict[int, str] = field(default_factory=dict)

    def define(self, key: int, text: str) -> None:
        if not 0 <= key < COUNT:
            raise ValueError(f"special function keys are f0-f{COUNT - 1}, not f{key}")
        if text:
            self.definitions[key] = text
        else:
            self.definitions.pop(key, None)

    def text(self, key: int) -> str:
        """What pressing the key types ('' if it is not defined)."""
        return self.definitions.get(key, "")

    def labels(self) -> str:
        return "  ".join(f"f{k}={v}" for k, v in sorted(self.definitions.items()))
