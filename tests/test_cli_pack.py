"""particula-mj run / convert / analyze / export as a user runs them."""

import json
from pathlib import Path

import h5py
import numpy as np
import pytest

import particula_mj
from particula_mj.analysis import analyze
from particula_mj.cli import main
from particula_mj.commands import _describe
from particula_mj.examples import EXAMPLES as EXAMPLE_FILES
from particula_mj.io.hdf5 import SCHEMA_VERSION
from particula_mj.io.particula import read_parameters
from particula_mj.pack import Pack
from particula_mj.examples import examples_dir

EXAMPLES = examples_dir()  # Particula's example files, shipped in particula_mj/assets/particula


@pytest.fixture(scope="module")
def pack_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "pack.h5"
    rc = main(["run", "--out", str(out), "--set", "grain_count=60", "--set", "layers.0.rest_time=0.1", "--quiet"])
    assert rc == 0
    return out


def test_run_default_writes_a_loadable_pack(pack_file):
    pack = Pack.load(pack_file)
    assert pack.n == 60
    assert pack.shapes[0].kind == "perlin"
    with h5py.File(pack_file) as f:
        assert "<mujoco" in f.attrs["model_xml"]
        assert "grain_count = 60" in f.attrs["spec_toml"]
        assert json.loads(f.attrs["provenance"])["wall_time"]["total"] > 0
    assert not Path(str(pack_file) + ".part").exists()


def test_summary_of_a_small_pack_gives_an_interior_or_says_why(pack_file):
    # 60 grains: the summary once said 'None' or failed on formatting it, after the file was
    # written. The default band adapts to the pack (1-4 mean diameters) and is named; a band
    # that leaves no interior is reported in words.
    pack = Pack.load(pack_file)
    text = _describe(pack)
    assert "None" not in text and "nan" not in text
    assert "wall band 1 d" in text
    porosity = analyze(pack, wall_band=4.0)["porosity"]
    assert porosity["interior"] is None
    assert porosity["interior_error"].startswith("no interior region: wall_band = 4.0")


def test_examples_are_shipped_listed_and_copied(tmp_path, capsys):
    package = Path(particula_mj.__file__).resolve().parent
    assert EXAMPLES.resolve().parent.name == "assets" and EXAMPLES.resolve().parent.parent == package.parent \
        or package in EXAMPLES.resolve().parents  # source checkout (assets/ beside the package) or installed
    assert "Al Ibrahim" in (EXAMPLES / "ORIGIN.md").read_text()
    assert main(["examples"]) == 0
    listing = capsys.readouterr().out
    for name, file in EXAMPLE_FILES.items():
        assert name in listing and file in listing
    dest = tmp_path / "ex"
    assert main(["examples", "--copy", str(dest)]) == 0
    copied = {str(p.relative_to(dest)) for p in dest.rglob("*") if p.is_file()}
    assert copied == {*EXAMPLE_FILES.values(), "ORIGIN.md", "PDFs/Mono.txt", "PDFs/Uniform.txt", "PDFs/Poly.txt",
                      "PDFs/PDFLogNorm_mean_1_std_0.5.txt"}
    # a copy works on its own: its size-PDF tables are found next to it
    spec = read_parameters(dest / EXAMPLE_FILES["realistic"])
    paths = {g.size.path for layer in spec.layers for g in layer.groups}
    assert paths and all(Path(p).parent == (dest / "PDFs").resolve() for p in paths)


def test_box_grains_pack(tmp_path):
    """Packs of box grains failed on the curvature histogram of their flat faces."""
    out = tmp_path / "box.h5"
    assert main(["run", "--out", str(out), "--set", "grain_count=20", "--set", "layers.0.rest_time=0.1",
                 "--set", 'layers.0.groups.0.shape.kind="box"', "--set", "layers.0.groups.0.shape.box_ratios=[1, 1.5, 2]",
                 "--quiet"]) == 0
    pack = Pack.load(out)
    assert pack.n == 20 and {s.kind for s in pack.shapes} == {"box"}
    # volume sizing: each box holds the volume of the sphere of its target diameter
    np.testing.assert_allclose(pack.volume, np.pi / 6 * pack.scale ** 3, rtol=1e-9)


def test_analyze_json(pack_file, capsys):
    assert main(["analyze", str(pack_file), "--json", "--voxels-per-diameter", "8"]) == 0
    res = json.loads(capsys.readouterr().out)
    bulk = res["porosity"]["bulk"]["mesh"]["porosity"]
    assert 0.25 < bulk < 0.7
    assert res["n_grains"] == 60


def test_export_mesh_voxels_results(pack_file, tmp_path):
    assert main(["export", str(pack_file), "mesh", "--out", str(tmp_path / "pack.stl"), "--quiet"]) == 0
    assert (tmp_path / "pack.stl").stat().st_size > 0
    assert main(["export", str(pack_file), "voxels", "--out", str(tmp_path / "v.npy"), "--quiet"]) == 0
    pore = np.load(tmp_path / "v.npy")
    assert pore.dtype == bool and 0.2 < pore.mean() < 0.9
    assert main(["export", str(pack_file), "results-dat", "--out", str(tmp_path / "Results.dat"), "--quiet"]) == 0
    assert len((tmp_path / "Results.dat").read_text().strip().splitlines()) >= 60


def test_particula_file_runs_and_converts(tmp_path):
    params = EXAMPLES / "Parameters_01_HelloWorld.txt"
    out = tmp_path / "hello.h5"
    assert main(["run", "--example", "helloworld", "--out", str(out), "--set", "grain_count=30", "--quiet"]) == 0
    pack = Pack.load(out)
    assert pack.n == 30 and pack.shapes[0].kind == "sphere"  # Hello World: mono-sized spheres
    with h5py.File(out) as f:
        assert f.attrs["schema_version"] == SCHEMA_VERSION and f.attrs["format_version"] == 1
    toml = tmp_path / "hello.toml"
    assert main(["convert", str(params), str(toml), "--quiet"]) == 0
    assert "grain_count = 100" in toml.read_text()


@pytest.mark.parametrize("argv, needle", [
    (["run", "missing.toml"], "SPEC"),
    (["run", "--set", "grain_count=0"], "grain_count"),
    (["run", "--set", "nonsense"], "--set"),
    (["run", "--out", "pack.txt"], "--out"),
    (["analyze", "missing.h5"], "not found"),
    (["sweep", "grain_count", "10", "--backend", "cpu", "--out", "x.csv"], "--out"),
    # no spec file and two values: the field is not mistaken for a spec file
    (["sweep", "layers.0.groups.0.shape.amplitude", "0.1", "abc"], "layers[0].groups[0].shape.amplitude = 'abc'"),
    # an error raised inside the process pool reaches the user as the same one line
    (["sweep", "layers.0.groups.0.shape.amplitude", "0.1", "0.4", "--workers", "2", "--realizations", "1",
      "--set", "grain_count=60", "--set", "container.auto_size=false", "--set", "container.size=[0.01, 0.01, 0.1]"],
     "container.size"),   # a box narrower than two grains, found while planning in the worker
])
def test_bad_input_is_one_line_exit_2(argv, needle, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0]


def test_not_a_pack_file(tmp_path, capsys):
    bad = tmp_path / "x.h5"
    with h5py.File(bad, "w") as f:
        f["a"] = 1
    assert main(["analyze", str(bad)]) == 2
    assert "not a particula_mj pack" in capsys.readouterr().err
