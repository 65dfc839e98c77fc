"""The table of block types (``Block`` subclasses) by YAML type name, with types
loaded on first use."""
from __future__ import annotations

import importlib

__all__ = ["Registry", "REGISTRY", "register"]


class Registry(dict):
    """Block types by type name: a dict, except that :meth:`lazy` names a type whose
    module is imported only when the type is first looked up (``[]``, ``get``) or the
    registry is listed (iteration, ``len``, ``keys``/``values``/``items``), so that
    ``import blocks`` need not load, e.g., the FMU block and its ctypes bindings."""

    def __init__(self):
        super().__init__()
        self._lazy: dict[str, str] = {}

    def lazy(self, type_name: str, module: str) -> None:
        """``type_name`` is registered by importing ``module``, when it is first needed."""
        if not dict.__contains__(self, type_name):
            self._lazy[type_name] = module

    def add(self, cls: type) -> None:
        self._lazy.pop(cls.type_name, None)  # its module is being imported now
        if dict.get(self, cls.type_name, cls) is not cls:
            raise TypeError(f"block type '{cls.type_name}' registered twice")
        self[cls.type_name] = cls

    def _load(self) -> None:
        while self._lazy:
            importlib.import_module(self._lazy.popitem()[1])

    def __missing__(self, type_name: str):
        module = self._lazy.pop(type_name, None)
        if module is not None:
            importlib.import_module(module)
            if dict.__contains__(self, type_name):
                return dict.__getitem__(self, type_name)
        raise KeyError(type_name)

    def get(self, type_name, default=None):
        try:
            return self[type_name]
        except KeyError:
            return default

    def __contains__(self, type_name) -> bool:
        return dict.__contains__(self, type_name) or type_name in self._lazy

    def __iter__(self):
        self._load()
        return super().__iter__()

    def __len__(self) -> int:
        self._load()
        return super().__len__()

    def keys(self):
        self._load()
        return super().keys()

    def values(self):
        self._load()
        return super().values()

    def items(self):
        self._load()
        return super().items()


REGISTRY: Registry = Registry()


def register(cls: type) -> type:
    """Class decorator: make a block type available to YAML diagrams."""
    if not cls.type_name:
        raise TypeError(f"{cls.__name__} has no type_name")
    REGISTRY.add(cls)
    return cls
