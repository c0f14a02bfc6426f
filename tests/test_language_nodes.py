"""The syntax tree's record classes behave as the standard frozen dataclasses would.

Every class the package makes with ``nodes.dataclass(frozen=True)`` is compared with a
twin made by :func:`dataclasses.dataclass` from the same annotations and defaults: the
fields (names, defaults, compare), construction by position, keyword and default, the
errors of a wrong call, ``repr``, equality and hashing, the frozen attributes,
``dataclasses.replace`` and ``__match_args__``.
"""
from __future__ import annotations

import dataclasses
import importlib
from dataclasses import MISSING, FrozenInstanceError

import pytest

from hp9830.language import nodes

MODULES = ["hp9830.language.ast", "hp9830.language.advanced2_syntax",
           "hp9830.language.format_spec", "hp9830.language.entry",
           "hp9830.language.cassette_syntax"]


def records() -> list[type]:
    found = []
    for name in MODULES:
        module = importlib.import_module(name)
        for value in vars(module).values():
            if isinstance(value, type) and value.__module__ == name \
                    and dataclasses.is_dataclass(value) \
                    and value.__init__.__module__ == nodes.__name__:
                found.append(value)
    return found


def twin(cls: type) -> type:
    """The same record made by the standard decorator."""
    namespace = {"__annotations__": {f.name: f.type for f in dataclasses.fields(cls)},
                 "__qualname__": cls.__qualname__,
                 "__module__": cls.__module__}
    for f in dataclasses.fields(cls):
        if f.default is not MISSING:
            namespace[f.name] = dataclasses.field(default=f.default, compare=f.compare)
    return dataclasses.dataclass(frozen=True)(type(cls.__name__, (), namespace))


def samples(cls: type) -> list[tuple]:
    n = len(dataclasses.fields(cls))
    return [tuple(range(n)), tuple(range(1, n + 1)), tuple(["x"] * n), tuple(range(n))]


def test_the_records_are_made_by_the_quick_decorator() -> None:
    found = records()
    assert len(found) > 60


@pytest.mark.parametrize("cls", records(), ids=lambda c: c.__name__)
def test_a_record_behaves_as_its_standard_twin(cls: type) -> None:
    other = twin(cls)
    ours, theirs = dataclasses.fields(cls), dataclasses.fields(other)
    assert [(f.name, f.default, f.compare, f.type) for f in ours] == \
        [(f.name, f.default, f.compare, f.type) for f in theirs]
    assert cls.__match_args__ == other.__match_args__
    made = [(cls(*args), other(*args)) for args in samples(cls)]
    for (a, ta), (b, tb) in zip(made, made[1:] + made[:1]):
        assert repr(a) == repr(ta)
        assert (a == b) == (ta == tb) and (a != b) == (ta != tb)
        assert hash(a) == hash(ta)
        assert (a == ta) is False and a.__eq__(ta) is NotImplemented
    a, ta = made[0]
    names = [f.name for f in ours]
    if names:
        keywords = {name: "k" for name in names}
        assert repr(cls(**keywords)) == repr(other(**keywords))
        assert repr(dataclasses.replace(a, **{names[0]: 9})) == repr(dataclasses.replace(ta, **{names[0]: 9}))
        with pytest.raises(FrozenInstanceError):
            setattr(a, names[0], 1)
        with pytest.raises(FrozenInstanceError):
            delattr(a, names[0])
        required = [f.name for f in ours if f.default is MISSING]
        if required:
            with pytest.raises(TypeError):
                cls()
            with pytest.raises(TypeError):
                cls(*samples(cls)[0][:len(required)], **{required[0]: 1})
    for f in ours:
        if f.default is not MISSING:
            assert getattr(cls, f.name) == f.default
            partial = cls(*samples(cls)[0][:names.index(f.name)])
            assert getattr(partial, f.name) == f.default
    with pytest.raises(TypeError):
        cls(*range(len(names) + 1))
    with pytest.raises(TypeError):
        cls(*samples(cls)[0], unknown=1)
    with pytest.raises(FrozenInstanceError):
        a.extra = 1


def test_other_classes_go_to_the_standard_decorator() -> None:
    @nodes.dataclass
    class Open:
        items: list = dataclasses.field(default_factory=list)

    @nodes.dataclass(frozen=True)
    class Factory:
        items: tuple = dataclasses.field(default_factory=tuple)

    assert Open.__init__.__module__ != nodes.__name__
    assert Factory.__init__.__module__ != nodes.__name__
    Open().items.append(1)
    assert Factory().items == ()
