"""Frozen record classes for the syntax tree, made without generated source code.

``dataclass(frozen=True)`` here makes the same class as :func:`dataclasses.dataclass`
with ``frozen=True`` for a plain record (fields with simple defaults or ``field(default=...,
compare=...)``, no base class but another such record, no methods of its own that the
decorator would replace):
the same ``__init__`` signature, ``__repr__``, ``__eq__``, ``__hash__``, frozen
``__setattr__``, ``__match_args__`` and ``__dataclass_fields__`` (so ``dataclasses.fields``,
``is_dataclass`` and ``replace`` work).  The standard decorator compiles each method from
source with ``exec``, about a millisecond a class, which for the eighty-odd classes of
the tree is most of the time the package takes to import; these methods are shared
functions over the field names instead.  Anything else goes to the standard decorator.
"""
from __future__ import annotations

import dataclasses
from dataclasses import MISSING, Field, FrozenInstanceError
from operator import attrgetter
from typing import Any, Callable

#: the class attributes the standard decorator would not overwrite
_OWN = ("__init__", "__repr__", "__eq__", "__hash__", "__setattr__", "__delattr__",
        "__post_init__", "__slots__", "__match_args__")
_FIELD_KIND = getattr(dataclasses, "_FIELD", None)


@dataclasses.dataclass(frozen=True)
class _Model:
    """A standard frozen dataclass: its parameters are those of every quick record (a
    subclass made by the standard decorator reads them)."""


_PARAMS = _Model.__dataclass_params__


def dataclass(cls: type | None = None, /, *, frozen: bool = False, **options: Any):
    """``dataclasses.dataclass``, quicker for a plain frozen record."""
    def wrap(c: type) -> type:
        fields = _plain_fields(c) if frozen and not options else None
        if fields is None:
            return dataclasses.dataclass(c, frozen=frozen, **options)
        return _record(c, fields)
    return wrap if cls is None else wrap(cls)


def _plain_fields(cls: type) -> list[Field] | None:
    """The fields of a plain record, or None for a class the standard decorator must make."""
    if _FIELD_KIND is None or any(n in cls.__dict__ for n in _OWN):
        return None
    fields: list[Field] = []
    if cls.__bases__ != (object,):
        base = cls.__bases__[0]
        if len(cls.__bases__) > 1 or base.__init__.__module__ != __name__:
            return None                 # only a quick record may be the base of one
        fields = list(base.__dataclass_fields__.values())
    annotations = cls.__dict__.get("__annotations__", {})
    if any(f.name in annotations for f in fields):
        return None
    seen_default = any(f.default is not MISSING for f in fields)
    for name, kind in annotations.items():
        if not isinstance(kind, str) or kind.startswith(("ClassVar", "InitVar", "typing.", "dataclasses.")) \
                or "KW_ONLY" in kind:
            return None
        default = cls.__dict__.get(name, MISSING)
        if isinstance(default, Field):
            f = default
            if f.default_factory is not MISSING or not f.init or not f.repr or f.hash is not None \
                    or f.kw_only not in (MISSING, False) or f.metadata:
                return None
        else:
            if default is not MISSING and not isinstance(default, (int, str, bool, tuple, type(None))):
                return None
            f = dataclasses.field(default=default)
        if f.default is MISSING and seen_default:
            return None                 # the standard decorator raises its TypeError
        seen_default = seen_default or f.default is not MISSING
        f.name, f.type, f.kw_only = name, kind, False
        f._field_type = _FIELD_KIND
        fields.append(f)
    return fields


def _record(cls: type, fields: list[Field]) -> type:
    names = tuple(f.name for f in fields)
    count = len(names)
    defaults = {f.name: f.default for f in fields if f.default is not MISSING}
    compared = [f.name for f in fields if f.compare]
    key: Callable[[Any], tuple]
    if not compared:
        def key(_: Any) -> tuple:
            return ()
    elif len(compared) == 1:
        one = attrgetter(compared[0])

        def key(obj: Any) -> tuple:
            return (one(obj),)
    else:
        key = attrgetter(*compared)
    qualname = cls.__qualname__

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        if not kwargs and len(args) == count:
            self.__dict__.update(zip(names, args))
            return
        if len(args) > count:
            raise TypeError(f"{qualname}.__init__() takes {count + 1} positional arguments "
                            f"but {len(args) + 1} were given")
        values = dict(zip(names, args))
        for name in names[len(args):]:
            if name in kwargs:
                values[name] = kwargs.pop(name)
            elif name in defaults:
                values[name] = defaults[name]
            else:
                raise TypeError(f"{qualname}.__init__() missing 1 required positional "
                                f"argument: '{name}'")
        if kwargs:
            name = next(iter(kwargs))
            if name in values:
                raise TypeError(f"{qualname}.__init__() got multiple values for argument '{name}'")
            raise TypeError(f"{qualname}.__init__() got an unexpected keyword argument '{name}'")
        self.__dict__.update(values)

    def __repr__(self) -> str:
        inner = ", ".join(f"{name}={getattr(self, name)!r}" for name in names)
        return f"{self.__class__.__qualname__}({inner})"

    def __eq__(self, other: Any) -> Any:
        if other.__class__ is self.__class__:
            return key(self) == key(other)
        return NotImplemented

    def __hash__(self) -> int:
        return hash(key(self))

    def __setattr__(self, name: str, value: Any) -> None:
        if type(self) is cls or name in names:
            raise FrozenInstanceError(f"cannot assign to field {name!r}")
        super(cls, self).__setattr__(name, value)

    def __delattr__(self, name: str) -> None:
        if type(self) is cls or name in names:
            raise FrozenInstanceError(f"cannot delete field {name!r}")
        super(cls, self).__delattr__(name)

    for method in (__init__, __repr__, __eq__, __hash__, __setattr__, __delattr__):
        method.__qualname__ = f"{qualname}.{method.__name__}"
        setattr(cls, method.__name__, method)
    for f in fields:
        if isinstance(cls.__dict__.get(f.name), Field):
            if f.default is MISSING:
                delattr(cls, f.name)
            else:
                setattr(cls, f.name, f.default)
    cls.__dataclass_fields__ = {f.name: f for f in fields}
    cls.__dataclass_params__ = _PARAMS
    cls.__match_args__ = names
    if cls.__doc__ is None:
        cls.__doc__ = f"{cls.__name__}({', '.join(names)})"
    return cls
