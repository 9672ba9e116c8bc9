"""Every bad input: exit code 2 (a failed run: 1), exactly one line on stderr, no traceback,
and no file left behind. Each command fails before any simulation, so these are fast."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import h5py
import pytest

from particula_mj.cli import main
from particula_mj.examples import example_path


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """An empty current folder with a spec file, a folder and a plain file in it."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "spec.toml").write_text("grain_count = 20\n")
    (tmp_path / "afolder").mkdir()
    (tmp_path / "afile").write_text("x")
    (tmp_path / "dir.h5").mkdir()
    return tmp_path


def _listing(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def _fails(argv: list[str], folder: Path, capsys, expect: str, code: int = 2) -> str:
    before = _listing(folder)
    rc = main(argv)
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert rc == code, captured.err
    assert len(lines) == 1, captured.err
    assert lines[0].startswith("particula-mj: ") and "Traceback" not in captured.err
    assert expect in lines[0], lines[0]
    assert _listing(folder) == before  # nothing written, not even a temporary file
    return lines[0]


SPEC_ERRORS = [
    (["run", "--set", "layers.5.name=x"], "layers has 1 item(s): index it with 0 to 0"),
    (["run", "--set", "layers.0.groups.3.friction=0.1"], "layers.0.groups has 1 item(s)"),
    (["run", "--set", "layers.first.name=x"], "layers has 1 item(s)"),
    (["run", "--set", "grain_count.x=5"], "grain_count = 300 is a single value, it has no field 'x'"),
    (["run", "--set", "grain_count..x=5"], "empty name between dots"),
    (["run", "--seed", "99999999999999999999999"], "argument --seed: '99999999999999999999999' must be an integer"),
    (["run", "--set", "seed=99999999999999999999999"], "seed = 99999999999999999999999: must be an integer in [0,"),
    (["run", "--set", "seed=-1"], "seed = -1"),
    (["run", "--set", 'solver.solimp=["a", "b", "c"]'], "solver.solimp = ['a', 'b', 'c']: item 0 ('a') must be a finite number"),
    (["run", "--set", "solver.solimp=[0.9, 0.1, 0.001]"], "0 < dmin <= dmax < 1"),
    (["run", "--set", "layers.0.groups.0.shape.box_ratios=[1, 1, inf]"],
     "layers[0].groups[0].shape.box_ratios = [1, 1, inf]: item 2 (inf) must be a finite number"),
    (["run", "--set", "layers.0.groups.0.shape.semi_axes=[1, nan, 1]"],
     "layers[0].groups[0].shape.semi_axes = [1, nan, 1]: item 1 (nan) must be a finite number"),
    (["run", "--set", "container.size=[0.1, 0.1, inf]"], "container.size"),
    (["run", "afolder"], "SPEC = 'afolder': is a folder, not a spec file"),
    (["run", "missing.toml"], "SPEC = 'missing.toml': file not found"),
    (["run", "--example", "nope"], "argument --example: invalid choice: 'nope'"),
    (["run", "spec.toml", "--example", "helloworld"], "give a SPEC file ('spec.toml') or --example, not both"),
]


@pytest.mark.parametrize("argv, expect", SPEC_ERRORS, ids=[" ".join(a) for a, _ in SPEC_ERRORS])
def test_bad_spec_input_is_one_line(argv, expect, workdir, capsys):
    _fails(argv, workdir, capsys, expect)


OUTPUT_ERRORS = [
    (["run", "--out", "/proc/x.h5"], "--out = '/proc/x.h5': cannot write into folder '/proc'"),
    (["run", "--out", "dir.h5"], "--out = 'dir.h5': is a folder; give a file name inside it"),
    (["run", "--out", "afolder"], "must end in .h5 or .hdf5"),
    (["run", "--out", "nodir/x.h5"], "folder 'nodir' does not exist"),
    (["run", "--out", "afile/x.h5"], "'afile' is not a folder"),
    (["run", "--results-dat", "nodir/R.dat"], "--results-dat = 'nodir/R.dat': folder 'nodir' does not exist"),
    (["run", "--results-dat", "/proc/R.dat"], "cannot write into folder '/proc'"),
    (["run", "--results-dat", "afolder"], "is a folder"),
    (["sweep", "grain_count", "20", "--packs", "/proc/packs"], "--packs = '/proc/packs': cannot write into folder"),
    (["sweep", "grain_count", "20", "--packs", "afile"], "--packs = 'afile': is a file, not a folder"),
    (["sweep", "grain_count", "20", "--out", "/proc/s.h5"], "--out = '/proc/s.h5'"),
    (["convert", str(example_path("helloworld")), "nodir/x.toml"], "TOML = 'nodir/x.toml': folder 'nodir' does not exist"),
    (["convert", str(example_path("helloworld")), "/proc/x.toml"], "TOML = '/proc/x.toml': cannot write into folder"),
    (["grain", "--out", "/proc/g.stl"], "--out = '/proc/g.stl': cannot write into folder '/proc'"),
    (["examples", "--copy", "afile"], "--copy = 'afile': is a file, not a folder"),
    (["render", "missing.h5", "--out", "/proc/p.png"], "--out = '/proc/p.png': cannot write into folder '/proc'"),
    (["render", "missing.h5", "--out", "nodir/p.png"], "folder 'nodir' does not exist"),
    (["export", "missing.h5", "mesh", "--out", "dir.h5"], "must end in .stl or .ply or .obj or .vtu or .vtk"),
]


@pytest.mark.parametrize("argv, expect", OUTPUT_ERRORS, ids=[" ".join(a) for a, _ in OUTPUT_ERRORS])
def test_unwritable_output_fails_before_any_work(argv, expect, workdir, capsys):
    # the error names the user's path (not a temporary file) and comes before simulating:
    # 'run --results-dat nodir/R.dat' used to leave pack.h5 behind
    line = _fails(argv, workdir, capsys, expect)
    assert ".tmp" not in line and ".part" not in line and "Errno" not in line


ARGUMENT_ERRORS = [
    (["sweep", "--workers", "0", "grain_count", "5", "6"], "argument --workers: '0' must be an integer >= 1"),
    (["sweep", "--realizations", "0", "grain_count", "5"], "argument --realizations"),
    (["sweep", "spec.toml", "grain_count"], "needs a spec field and at least one value: "
                                            "'particula-mj sweep spec.toml grain_count VALUE ...'"),
    (["sweep", "grain_count"], "needs a spec field and at least one value"),
    (["sweep", "spec.toml"], "needs a spec field and at least one value"),
    (["sweep", "grain_count", "abc"], "grain_count = 'abc': must be an integer"),
    (["analyze", "p.h5", "--wall-band", "-1"], "argument --wall-band: '-1' must be >= 0"),
    (["analyze", "p.h5", "--voxels-per-diameter", "0"], "argument --voxels-per-diameter: '0' must be > 0"),
    (["analyze", "p.h5", "--voxels-per-diameter", "nan"], "must be a finite number"),
    (["export", "p.h5", "voxels", "--out", "v.npy", "--voxel-size", "-1"], "argument --voxel-size"),
    (["grain", "--count", "0"], "argument --count: '0' must be an integer >= 1"),
    (["render", "p.h5", "--width", "0"], "argument --width: '0' must be an integer >= 1"),
    (["grain", "--diameter", "inf"], "argument --diameter: 'inf' must be a finite number"),
    (["grain", "--shape", "box", "--box-ratios", "1", "1", "inf"], "box_ratios = (1.0, 1.0, inf): must be three finite"),
]


@pytest.mark.parametrize("argv, expect", ARGUMENT_ERRORS, ids=[" ".join(a) for a, _ in ARGUMENT_ERRORS])
def test_bad_arguments_are_one_line_with_exit_2(argv, expect, workdir, capsys):
    _fails(argv, workdir, capsys, expect)


def test_damaged_pack_files(workdir, capsys):
    with h5py.File(workdir / "marker.h5", "w") as f:  # only the format attribute
        f.attrs["format"] = "particula_mj.pack"
    with h5py.File(workdir / "newer.h5", "w") as f:
        f.attrs["format"] = "particula_mj.pack"
        f.attrs["format_version"] = 2
        f.attrs["schema_version"] = "2.0"
    with h5py.File(workdir / "whole.h5", "w") as f:
        f.create_dataset("x", data=list(range(100000)))
    data = (workdir / "whole.h5").read_bytes()
    (workdir / "truncated.h5").write_bytes(data[: len(data) // 3])
    (workdir / "whole.h5").unlink()
    _fails(["analyze", "marker.h5"], workdir, capsys, "'marker.h5' is not a complete particula_mj pack")
    _fails(["analyze", "truncated.h5"], workdir, capsys, "'truncated.h5' is not a complete particula_mj pack")
    _fails(["analyze", "newer.h5"], workdir, capsys, "schema version 2.0, newer than this particula_mj reads")
    _fails(["export", "truncated.h5", "mesh", "--out", "m.stl"], workdir, capsys, "not a complete particula_mj pack")
    _fails(["analyze", "spec.toml"], workdir, capsys, "is not an HDF5 file")
    _fails(["analyze", "none.h5"], workdir, capsys, "not found")


def test_console_script_prints_one_line(tmp_path):
    """The installed entry point, in its own process: exit code and stderr as a shell sees them."""
    proc = subprocess.run([sys.executable, "-m", "particula_mj.cli", "run", "--set", "layers.5.name=x"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        "particula-mj: error: layers.5.name = 'x': layers has 1 item(s): index it with 0 to 0"]
    assert proc.stdout == "" and list(tmp_path.iterdir()) == []


def test_every_argument_is_explained_with_its_default():
    """--help of every subcommand: each argument has a help text, and one with a default
    value (other than off/None) names it."""
    import argparse

    from particula_mj.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    missing = []
    for name, command in sub.choices.items():
        for action in command._actions:
            if isinstance(action, argparse._HelpAction):
                continue
            text = action.help or ""
            if not text:
                missing.append(f"{name} {action.dest}: no help")
            elif action.default not in (None, False, argparse.SUPPRESS) and "default" not in text:
                missing.append(f"{name} {action.dest}: default {action.default!r} not named")
    assert missing == []
