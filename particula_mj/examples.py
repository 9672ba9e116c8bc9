"""Particula's six example parameter files, shipped with the package.

They live in ``particula_mj/assets/particula/`` (with their size-PDF tables in ``PDFs/`` and
an ``ORIGIN.md`` note: they come from Particula's repository, Al Ibrahim et al. 2019).
``particula-mj examples`` lists them, ``particula-mj examples --copy DIR`` copies them, and
``particula-mj run --example NAME`` builds one.
"""

from __future__ import annotations

import shutil
from importlib import resources
from pathlib import Path

from .io._atomic import atomic_path
from .spec import SpecError

EXAMPLES = {
    "helloworld": "Parameters_01_HelloWorld.txt",
    "finingupward": "Parameters_02_FiningUpward.txt",
    "realistic": "Parameters_03_Realistic.txt",
    "layers": "Parameters_04_Layers.txt",
    "shake": "Parameters_05_Shake.txt",
    "complex": "Parameters_06_Complex.txt",
}
"""Example name -> Particula parameter file name."""


def examples_dir() -> Path:
    """The folder holding the example files (inside the installed package)."""
    return Path(str(resources.files("particula_mj.assets") / "particula"))


def example_path(name: str) -> Path:
    """The parameter file of example ``name`` (a key of :data:`EXAMPLES`)."""
    if name not in EXAMPLES:
        raise SpecError("--example", name, "must be one of " + ", ".join(EXAMPLES))
    return examples_dir() / EXAMPLES[name]


def example_note(name: str) -> str:
    """The example's own description (its ``Notes = ...`` line)."""
    for line in example_path(name).read_text().splitlines():
        if line.startswith("Notes"):
            return line.split("=", 1)[1].strip()
    return ""


def copy_examples(folder: str | Path) -> list[Path]:
    """Copy the parameter files, ``PDFs/`` and ``ORIGIN.md`` into ``folder`` (created if
    missing; existing files of the same names are replaced). Returns the files written."""
    src, dest = examples_dir(), Path(folder)
    (dest / "PDFs").mkdir(parents=True, exist_ok=True)
    written = []
    for rel in [*EXAMPLES.values(), "ORIGIN.md", *(f"PDFs/{p.name}" for p in sorted((src / "PDFs").glob("*.txt")))]:
        with atomic_path(dest / rel) as tmp:
            shutil.copyfile(src / rel, tmp)
        written.append(dest / rel)
    return written


__all__ = ["EXAMPLES", "examples_dir", "example_path", "example_note", "copy_examples"]
