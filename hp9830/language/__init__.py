"""The keyboard language: grammar, AST, entry rules, listing.

lark takes the third-party ``regex`` module when it is installed, though a grammar of
plain ``re`` patterns (this one) never uses it; importing ``regex`` costs more than all of
lark.  lark is therefore imported here, first, with ``regex`` hidden; the module stays
importable for everything else.
"""
from __future__ import annotations

import sys

_HIDDEN = "regex" not in sys.modules
if _HIDDEN:
    sys.modules["regex"] = None          # type: ignore[assignment]  # import regex fails
try:
    import lark  # noqa: F401  (lark.utils and lark.lark look for regex once, at import)
finally:
    if _HIDDEN:
        del sys.modules["regex"]
