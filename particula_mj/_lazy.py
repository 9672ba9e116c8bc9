"""PEP 562 lazy exports: a package's public names, each imported from its module on first use,
so that importing the package (or one of its light submodules) loads no MuJoCo, JAX or SciPy."""

from __future__ import annotations

from importlib import import_module
from typing import Callable


def lazy_exports(package: str, table: dict[str, str]) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """The ``__getattr__`` and ``__dir__`` of ``package`` exporting ``table``.

    Args:
        package: the package's ``__name__``.
        table: public name -> module (relative to ``package``, e.g. '.pack') that defines it,
            or 'module:attribute' where the module calls it otherwise.
    """

    def __getattr__(name: str) -> object:
        where = table.get(name)
        if where is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        module, _, attr = where.partition(":")
        return getattr(import_module(module, package), attr or name)

    def __dir__() -> list[str]:
        return sorted(table)

    return __getattr__, __dir__
