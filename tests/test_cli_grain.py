"""`particula-mj grain`: metrics as a table or JSON, mesh files, TOML input, one-line errors."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
import trimesh

from particula_mj.cli import build_parser, main

REPO = Path(__file__).resolve().parents[1]


def _run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_done_means_command(capsys):
    rc, out, err = _run(capsys, "grain", "--shape", "perlin", "--amplitude", "0.3", "--seed", "1", "--json")
    assert rc == 0 and err == ""
    d = json.loads(out)
    for key in ("volume", "area", "sphericity", "mean_curvature"):
        assert isinstance(d[key], float)
    assert d["kind"] == "perlin" and d["seed"] == 1
    assert d["volume"] == pytest.approx(math.pi * 0.01**3 / 6, rel=1e-9)     # default: 1 cm, volume sizing
    assert 0.9 < d["sphericity"] < 1.0


def test_table_output(capsys):
    rc, out, _ = _run(capsys, "grain", "--shape", "cylinder", "--diameter", "0.002", "--sizing", "inside_sphere")
    assert rc == 0
    assert "sphericity" in out and "cylinder" in out and "inside_sphere" in out
    assert "0.8736" in out


def test_count_gives_distinct_seeds(capsys):
    rc, out, _ = _run(capsys, "grain", "--shape", "perlin", "--amplitude", "0.5", "--count", "3", "--seed", "10", "--json")
    assert rc == 0
    d = json.loads(out)
    assert d["count"] == 3 and [g["seed"] for g in d["grains"]] == [10, 11, 12]
    assert len({g["area"] for g in d["grains"]}) == 3
    _, single, _ = _run(capsys, "grain", "--shape", "perlin", "--amplitude", "0.5", "--seed", "11", "--json")
    assert json.loads(single)["area"] == d["grains"][1]["area"]


@pytest.mark.parametrize("suffix", [".stl", ".ply", ".obj"])
def test_out_writes_mesh(tmp_path, capsys, suffix):
    path = tmp_path / f"grain{suffix}"
    rc, out, _ = _run(capsys, "grain", "--shape", "deformed_cube", "--amplitude", "0.3", "--out", str(path), "--json")
    assert rc == 0
    m = trimesh.load(path, force="mesh")
    assert m.is_watertight
    assert m.volume == pytest.approx(json.loads(out)["volume"], rel=1e-5)


def test_out_with_count_is_a_stem(tmp_path, capsys):
    rc, out, _ = _run(capsys, "grain", "--shape", "perlin", "--amplitude", "0.2", "--count", "2",
                      "--out", str(tmp_path / "g.stl"))
    assert rc == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g_000.stl", "g_001.stl"]
    assert "wrote" in out


def test_toml_input_and_flag_override(tmp_path, capsys):
    trimesh.creation.box(extents=(1.0, 1.0, 2.0)).export(tmp_path / "brick.stl")
    toml = tmp_path / "grain.toml"
    toml.write_text('diameter = 0.004\n[shape]\nkind = "mesh"\nmesh_path = "brick.stl"\nsizing = "inside_sphere"\n')
    rc, out, err = _run(capsys, "grain", "--toml", str(toml), "--json")
    assert rc == 0, err
    d = json.loads(out)
    assert d["kind"] == "mesh" and d["diameter"] == 0.004 and d["sizing"] == "inside_sphere"
    toml2 = tmp_path / "perlin.toml"
    toml2.write_text('kind = "perlin"\namplitude = 0.4\nfrequency = 3.0\nlacunarity = 0.5\n')
    _, a, _ = _run(capsys, "grain", "--toml", str(toml2), "--json")
    _, b, _ = _run(capsys, "grain", "--toml", str(toml2), "--amplitude", "0.0", "--json")
    assert json.loads(a)["sphericity"] < json.loads(b)["sphericity"]


def test_mesh_flag_implies_kind(tmp_path, capsys):
    trimesh.creation.icosphere(2).export(tmp_path / "ball.ply")
    rc, out, _ = _run(capsys, "grain", "--mesh", str(tmp_path / "ball.ply"), "--json")
    assert rc == 0 and json.loads(out)["kind"] == "mesh"


def _bad_inputs(tmp: Path):
    box = trimesh.creation.box()
    trimesh.Trimesh(box.vertices, box.faces[:-1], process=False).export(tmp / "open.stl")
    (tmp / "bad.toml").write_text('kind = "perlin"\nwobble = 3\n')
    (tmp / "broken.toml").write_text('kind = "perlin\n')
    return [
        (["--shape", "perlin", "--amplitude", "-0.3"], "amplitude"),
        (["--shape", "blob"], "--shape"),
        (["--shape", "ellipsoid", "--aspect-ratio", "0"], "aspect_ratio"),
        (["--shape", "ellipsoid", "--aspect-ratio", "-1"], "aspect_ratio"),
        (["--diameter", "-0.01"], "diameter"),
        (["--diameter", "0"], "diameter"),
        (["--octaves", "three"], "--octaves"),
        (["--count", "0"], "count"),
        (["--seed", "-2"], "seed"),
        (["--max-hull-vertices", "2"], "max_hull_vertices"),
        (["--mesh", str(tmp / "missing.stl")], "missing.stl"),
        (["--mesh", str(tmp / "open.stl")], "watertight"),
        (["--shape", "mesh"], "mesh_path"),
        (["--out", str(tmp / "grain.txt")], "--out"),
        (["--toml", str(tmp / "none.toml")], "none.toml"),
        (["--toml", str(tmp / "bad.toml")], "wobble"),
        (["--toml", str(tmp / "broken.toml")], "TOML"),
    ]


def test_bad_input_one_line_exit_2(tmp_path, capsys):
    for argv, name in _bad_inputs(tmp_path):
        rc, out, err = _run(capsys, "grain", *argv)
        assert rc == 2, argv
        lines = err.strip().splitlines()
        assert len(lines) == 1, (argv, err)
        assert lines[0].startswith("particula-mj: error: ") and name in lines[0], (argv, err)
        assert "Traceback" not in err and out == ""


def test_no_command_and_unknown_command(capsys):
    for argv in ([], ["bake"]):
        rc, _, err = _run(capsys, *argv)
        assert rc == 2 and len(err.strip().splitlines()) == 1 and err.startswith("particula-mj: error:")


def test_help_exits_zero(capsys):
    assert main(["grain", "--help"]) == 0
    assert "--amplitude" in capsys.readouterr().out


def test_parser_lists_grain():
    parser = build_parser()
    assert parser.parse_args(["grain", "--shape", "box"]).handler.__name__ == "_cmd_grain"


def test_process_exit_code_and_stderr():
    """The same contract seen from a shell: exit status 2 and a single stderr line."""
    proc = subprocess.run([sys.executable, "-m", "particula_mj.cli", "grain", "--amplitude", "-1"],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["particula-mj: error: amplitude = -1.0: must be a finite number >= 0"]
