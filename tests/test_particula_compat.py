"""Particula Parameters.txt -> PackSpec: the six examples, misspellings, errors, TOML conversion."""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import pytest

from particula_mj import spec as S
from particula_mj.io.particula import MAPPING, convert, mapping_markdown, read_parameters
from particula_mj.spec import SpecError
from particula_mj.examples import examples_dir

EXAMPLES = examples_dir()  # Particula's example files, shipped in particula_mj/assets/particula
DOCS = Path(__file__).resolve().parents[1] / "docs" / "particula.md"

# file -> (grain count, container, layers, [(shape, grading, PDF) per group])
EXPECTED = {
    "Parameters_01_HelloWorld.txt": (100, "box", 1, [("sphere", "random", "Mono")]),
    "Parameters_02_FiningUpward.txt": (1000, "box", 1, [("sphere", "fining_upward", "Uniform")]),
    "Parameters_03_Realistic.txt": (1000, "cylinder", 1, [("perlin", "random", "Poly")]),
    "Parameters_04_Layers.txt": (1000, "cylinder", 1, [("perlin", "random", "Poly")]),
    "Parameters_05_Shake.txt": (200, "cylinder", 2, [("perlin", "random", "Mono"), ("perlin", "random", "Mono")]),
    "Parameters_06_Complex.txt": (200, "cylinder", 2, [("sphere", "fining_upward", "Uniform"),
                                                       ("sphere", "fining_upward", "Uniform")]),
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_examples_load(name):
    count, kind, n_layers, groups = EXPECTED[name]
    spec, notes = read_parameters(EXAMPLES / name, with_notes=True)
    assert isinstance(spec, S.PackSpec)
    assert spec.grain_count == count
    assert spec.container.kind == kind and spec.container.auto_size
    assert spec.container.size == pytest.approx((0.05, 0.05, 0.05))  # [5 5 5] units x 1 cm
    assert spec.container.estimated_porosity == 0.54 and spec.container.friction == 0.6
    assert len(spec.layers) == n_layers
    got = [(g.shape.kind, g.grading, Path(g.size.path).stem) for layer in spec.layers for g in layer.groups]
    assert got == groups
    for layer in spec.layers:
        assert layer.rest_time == pytest.approx(3 * 0.1)  # 3 s x sqrt(0.01)
        for g in layer.groups:
            assert g.size.kind == "table" and Path(g.size.path).is_file()
            assert g.density == 2650 and g.friction == 0.6 and g.restitution == 0.1
    assert spec.solver.deposition_rate == pytest.approx(100.0)  # 10 /s / sqrt(0.01)
    assert notes and notes[0].startswith("Notes: ")
    S.loads(S.dumps(spec))  # valid through the TOML route too


def test_example_details():
    shake = read_parameters(EXAMPLES / "Parameters_05_Shake.txt")
    assert shake.protocol == "dense"
    assert [layer.shake for layer in shake.layers] == ["both", "both"]
    assert shake.shaking.translational and not shake.shaking.rotational
    assert shake.shaking.amplitude == 0.01
    assert shake.shaking.rotation == pytest.approx(math.pi * 0.0025)
    assert shake.shaking.frequency == 50.0  # 100 Hz PhysX steps -> 1000 Hz Froude-scaled -> capped
    assert [layer.proportion for layer in shake.layers] == [0.01, 0.99]
    big, small = (layer.groups[0] for layer in shake.layers)
    assert big.size.multiplier == pytest.approx(0.0175) and small.size.multiplier == pytest.approx(0.01)
    assert big.shape.amplitude == 0.2 and small.shape.amplitude == 0.1
    assert (big.shape.frequency, big.shape.lacunarity, big.shape.octaves, big.shape.persistence) == (1, 0.2, 6, 0.5)
    assert big.shape.sizing == "volume"
    hello = read_parameters(EXAMPLES / "Parameters_01_HelloWorld.txt")
    assert hello.protocol == "loose" and hello.layers[0].shake == "none"
    assert hello.container.buffer == S.Container().buffer and not hello.lid.enabled
    assert read_parameters(EXAMPLES / "Parameters_01_HelloWorld.txt", buffer=0.0).container.buffer == 0.0


def test_misspelled_keys_are_read_and_noted():
    spec, notes = read_parameters(EXAMPLES / "Parameters_01_HelloWorld.txt", with_notes=True)
    assert spec.shaking.amplitude == 0.005  # from 'Shaking Fracton'
    assert spec.shaking.rotation == pytest.approx(math.pi * 0.005)  # 'Shaking Roation Fraction'
    for old in ("Bounce Threashold", "Shake Transversly", "Shaking Fracton", "Shaking Roation Fraction"):
        assert any(f"'{old}'" in n for n in notes), old
    assert not any("unknown" in n for n in notes)


def _variant(tmp_path: Path, source: str, edits: dict[str, str | None], extra: str = "") -> Path:
    """Copy an example with some 'Key = Value' lines replaced (None deletes the line)."""
    if not (tmp_path / "PDFs").exists():
        shutil.copytree(EXAMPLES / "PDFs", tmp_path / "PDFs")
    lines = []
    for line in (EXAMPLES / source).read_text().splitlines():
        key = line.split("=", 1)[0].strip()
        if key in edits:
            if edits[key] is not None:
                lines.append(f"{key} = {edits[key]}")
            continue
        lines.append(line)
    out = tmp_path / "Parameters_test.txt"
    out.write_text("\n".join(lines) + "\n" + extra)
    return out


def test_unknown_key_is_a_note(tmp_path):
    path = _variant(tmp_path, "Parameters_06_Complex.txt", {}, extra="Gravity Multiplier = 2\nBed 5 Name = x\n")
    spec, notes = read_parameters(path, with_notes=True)
    assert any("unknown parameter 'Gravity Multiplier'" in n for n in notes)
    assert any("'Bed 5 Name' ignored" in n for n in notes)
    assert len(spec.layers) == 2


@pytest.mark.parametrize("edits, pattern", [
    ({"Grain Count Goal": "many"}, r"Grain Count Goal = 'many': must be an integer \(Parameters_test.txt line \d+\)"),
    ({"Container Type": "Sphere"}, r"Container Type = 'Sphere': must be one of Box, Cylinder \(.*line \d+\)"),
    ({"Container Scale": "[5 5]"}, r"Container Scale .*vector '\[x y z\]'"),
    ({"Modify Scale Automatically": "Yes"}, r"Modify Scale Automatically = 'Yes': must be True or False"),
    ({"Bed 1 Grain 1 Type": "Pebble"}, r"Bed 1 Grain 1 Type = 'Pebble': must be one of .*DeformedCube"),
    ({"Bed 1 Grain 1 PDF": "Nope"}, r"Bed 1 Grain 1 PDF = 'Nope': PDF file not found"),
    ({"Bed 1 Grain 1 Bounciness": "-1"}, r"Bed 1 Grain 1 Bounciness = -1.0: must be >= 0"),
    ({"Estimated Porosity": "1.5"}, r"Estimated Porosity -> Container.estimated_porosity = 1.5: must be in \[0, 1\)"),
    ({"Bed 1 Grain 1 Density": "0"}, r"Bed 1 Grain 1 Density -> GrainGroup.density = 0.0"),
    ({"Number of Beds": None}, r"Number of Beds = None: required parameter missing"),
])
def test_broken_files_name_the_key_and_line(tmp_path, edits, pattern):
    path = _variant(tmp_path, "Parameters_06_Complex.txt", edits)
    with pytest.raises(SpecError, match=pattern):
        read_parameters(path)


def test_line_without_equals_sign(tmp_path):
    path = _variant(tmp_path, "Parameters_06_Complex.txt", {}, extra="this line is broken\n")
    with pytest.raises(SpecError, match=r"Parameters_test.txt line \d+.*expected 'Key = Value'"):
        read_parameters(path)


def test_malformed_pdf_names_its_line(tmp_path):
    path = _variant(tmp_path, "Parameters_06_Complex.txt", {"Bed 1 Grain 1 PDF": "Broken"})
    (tmp_path / "PDFs" / "Broken.txt").write_text("0.5,1\n0.6 0.7 0.8\n")
    with pytest.raises(SpecError, match=r"Bed 1 Grain 1 PDF = .*Broken.txt.*line 2"):
        read_parameters(path)


def test_pdf_folder_beside_particula_data(tmp_path):
    """Particula's executable keeps PDFs/ beside Particula_Data/, where the parameters live."""
    data = tmp_path / "Particula_Data"
    data.mkdir()
    shutil.copytree(EXAMPLES / "PDFs", tmp_path / "PDFs")
    shutil.copy(EXAMPLES / "Parameters_02_FiningUpward.txt", data / "Parameters.txt")
    spec, notes = read_parameters(data / "Parameters.txt", with_notes=True)
    assert Path(spec.layers[0].groups[0].size.path) == (tmp_path / "PDFs" / "Uniform.txt").resolve()
    assert any("executable layout" in n for n in notes)


def test_shapes_and_size_factors(tmp_path):
    cube = read_parameters(_variant(tmp_path, "Parameters_06_Complex.txt", {"Bed 1 Grain 1 Type": "Cube",
                                                                            "Bed 2 Grain 1 Type": "DeformedCube"}))
    box, dcube = cube.layers[0].groups[0], cube.layers[1].groups[0]
    k = (6 / math.pi) ** (1 / 3)  # a cube of side D has the volume of a sphere of diameter k D
    assert box.shape.kind == "box" and box.size.multiplier == pytest.approx(0.01 * k)
    assert dcube.shape.kind == "deformed_cube" and dcube.size.multiplier == pytest.approx(0.01 * k)
    assert dcube.shape.amplitude == 0.1 and dcube.shape.sizing == "volume"
    ell = read_parameters(_variant(tmp_path, "Parameters_06_Complex.txt", {"Bed 1 Grain 1 Scale": "[1 2 0.5]",
                                                                           "Bed 2 Grain 1 Type": "Cube",
                                                                           "Bed 2 Grain 1 Scale": "[1 2 4]"}))
    sph, box = ell.layers[0].groups[0], ell.layers[1].groups[0]
    assert sph.shape.kind == "ellipsoid" and sph.shape.semi_axes == (1, 0.5, 2)  # Unity y (vertical) -> our z
    assert sph.size.multiplier == pytest.approx(0.01)  # (1 x 2 x 0.5)^(1/3) = 1
    assert box.shape.box_ratios == (1, 4, 2) and box.size.multiplier == pytest.approx(0.01 * k * 2)


def test_realistic_parameters(tmp_path):
    path = _variant(tmp_path, "Parameters_03_Realistic.txt", {
        "Bed 1 Grain 1 Parameters": "Amplitude = [.1 .3], Frequency = 2, Lacunarity = 2, OctaveCount = [3 4], "
                                    "Persistence = .4, ResizeType = ByRadiusOut, Seed = 7"})
    spec, notes = read_parameters(path, with_notes=True)
    shape = spec.layers[0].groups[0].shape
    assert shape.amplitude == pytest.approx(0.2) and shape.octaves == 4 and shape.frequency == 2
    assert shape.sizing == "contains_sphere"
    assert any("midpoint" in n for n in notes) and any("Seed = 7 ignored" in n for n in notes)
    path = _variant(tmp_path, "Parameters_03_Realistic.txt",
                    {"Bed 1 Grain 1 Parameters": "Amplitude = .1, ResizeType = Sideways"})
    with pytest.raises(SpecError, match="ResizeType must be ByVolume, ByRadiusIn or ByRadiusOut"):
        read_parameters(path)


def test_volume_proportions_and_length_scale(tmp_path):
    path = _variant(tmp_path, "Parameters_06_Complex.txt", {"Use Volume Proportion": "True",
                                                            "Bed 1 Cement After Deposition": "True"})
    spec, notes = read_parameters(path, with_notes=True, length_scale=1.0, seed=4)
    assert spec.proportions_by == "volume" and spec.seed == 4
    assert any("volume fractions" in n for n in notes)
    assert spec.layers[0].cement and not spec.layers[0].disappear
    assert spec.container.size == (5, 5, 5) and spec.layers[0].rest_time == 3
    assert spec.solver.deposition_rate == 10 and spec.layers[0].groups[0].size.multiplier == 1
    with pytest.raises(SpecError, match="length_scale"):
        read_parameters(path, length_scale=0)


def test_convert_round_trip(tmp_path):
    for name in sorted(EXPECTED):
        out = tmp_path / "specs" / (Path(name).stem + ".toml")
        out.parent.mkdir(exist_ok=True)
        notes = convert(EXAMPLES / name, out)
        assert S.load(out) == read_parameters(EXAMPLES / name)
        text = out.read_text()
        assert text.startswith("# Converted from Particula parameters")
        paths = re.findall(r'^path = "(.*)"$', text, flags=re.M)
        assert paths and not any(Path(p).is_absolute() for p in paths)  # portable: relative to the TOML
        assert len(notes) >= 1
    assert not list((tmp_path / "specs").glob(".*.tmp"))


def test_mapping_covers_every_example_key():
    patterns = [e.pattern() for e in MAPPING]
    for path in EXAMPLES.glob("Parameters_*.txt"):
        for line in path.read_text().splitlines():
            if "=" in line and not line.startswith("-"):
                key = line.split("=", 1)[0].strip()
                assert any(p.match(key) for p in patterns), key


def test_docs_table_is_current():
    text = DOCS.read_text()
    assert mapping_markdown() in text, "regenerate the table in docs/particula.md from mapping_markdown()"
    assert re.search(r"length_scale", text)


@pytest.mark.parametrize("kind, scale", [("Cube", "[1 1 1]"), ("Cube", "[1 2 0.5]"), ("DeformedCube", "[1 1 1]")])
def test_cube_grains_are_planned(tmp_path, kind, scale):
    """Particula 'Type = Cube' grains failed while planning (the curvature histogram of flat
    faces); planning computes every unit shape's metrics, without simulating."""
    from particula_mj.plan.population import plan_population

    path = _variant(tmp_path, "Parameters_01_HelloWorld.txt", {"Bed 1 Grain 1 Type": kind, "Bed 1 Grain 1 Scale": scale})
    spec = read_parameters(path).with_value("grain_count", 12)
    if kind == "Cube":  # Particula [x y z] -> our (x, z, y)
        x, y, z = (float(v) for v in scale.strip("[]").split())
        assert spec.layers[0].groups[0].shape.box_ratios == (x, z, y)
    pop = plan_population(spec)
    assert {g.kind for g in pop.shapes} == {"box" if kind == "Cube" else "deformed_cube"}
    assert pop.n == 12 and (pop.shape_volume > 0).all()
