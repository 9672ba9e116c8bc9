"""PackSpec: TOML round trip, dotted edits, validation messages naming the field."""

import pytest

from particula_mj import spec as S


def full_spec() -> S.PackSpec:
    shape = S.GrainShape(kind="perlin", amplitude=0.3, octaves=4, unique_shapes=8)
    size = S.SizeDistribution(kind="lognormal", mean=0.01, std=0.002, min_diameter=0.004)
    groups = (S.GrainGroup(name="a", shape=shape, size=size, proportion=2.0, friction=0.3),
              S.GrainGroup(name="b", grading="fining_upward"))
    layers = (S.Layer(name="bottom", groups=groups, cement=True),
              S.Layer(name="top", proportion=0.5, disappear=True, shake="after"))
    return S.PackSpec(name="t", grain_count=123, seed=7, proportions_by="volume", layers=layers,
                      container=S.Container(kind="cylinder", size=(0.1, 0.1, 0.2)),
                      solver=S.SolverSettings(preset="accurate", timestep=0.001, solimp=(0.9, 0.95, 1e-4)))


def test_toml_round_trip_is_exact():
    spec = full_spec()
    text = S.dumps(spec)
    again = S.loads(text)
    assert again == spec
    assert S.dumps(again) == text


def test_file_round_trip(tmp_path):
    spec = full_spec()
    S.dump(spec, tmp_path / "s.toml")
    assert S.load(tmp_path / "s.toml") == spec


def test_with_value_edits_one_nested_field():
    spec = full_spec()
    edited = spec.with_value("layers.0.groups.0.shape.amplitude", "0.7")
    assert edited.layers[0].groups[0].shape.amplitude == 0.7
    assert edited.layers[1] == spec.layers[1]
    assert spec.with_value("grain_count", "50").grain_count == 50


@pytest.mark.parametrize("text, field", [
    ("grain_count = 0", "grain_count"),
    ("protocol = 'shaken'", "protocol"),
    ("[container]\nkind = 'sphere'", "container.kind"),
    ("[container]\nsize = [0.1, -1, 0.1]", "container.size"),
    ("[[layers]]\n[[layers.groups]]\nfriction = -0.1", "layers[0].groups[0].friction"),
    ("[[layers]]\n[[layers.groups]]\n[layers.groups.shape]\nkind = 'blob'", "layers[0].groups[0].shape.kind"),
    ("[[layers]]\n[[layers.groups]]\n[layers.groups.shape]\namplitude = -1", "layers[0].groups[0].shape.amplitude"),
    ("[[layers]]\n[[layers.groups]]\n[layers.groups.size]\nkind = 'uniform'\nlow = 0.02\nhigh = 0.01",
     "layers[0].groups[0].size.high"),
    ("[solver]\nsolver = 'Jacobi'", "solver.solver"),
    ("[solver]\ntimestepp = 0.001", "solver.timestepp"),
    ("[solver]\nthreads = 0", "solver.threads"),
    ("[solver]\nthreads = 1.5", "solver.threads"),
    ("[solver]\nthreads = true", "solver.threads"),
    ("[solver]\nthreads = 100000", "solver.threads"),
    ("[solver]\nfreeze_depth = -1", "solver.freeze_depth"),
    ("[solver]\nfreeze_interval = 0", "solver.freeze_interval"),
    ("[solver]\nreopen_rounds = 0", "solver.reopen_rounds"),
    ("[solver]\nreopen_rounds = 1.5", "solver.reopen_rounds"),
    ("[solver]\nreopen_rounds = true", "solver.reopen_rounds"),
    ("[solver]\nimpratio = 0.5", "solver.impratio"),
    ("[solver]\nimpratio = 'hard'", "solver.impratio"),
    ("[solver]\nimpratio = true", "solver.impratio"),
    ("seed = 'abc'", "seed"),
])
def test_bad_fields_are_named(text, field):
    with pytest.raises(S.SpecError) as err:
        S.loads(text)
    assert err.value.field == field
    assert field in str(err.value)


def test_unknown_dotted_path_is_an_error():
    with pytest.raises(S.SpecError, match="solver.nothing"):
        S.PackSpec().with_value("solver.nothing", "1")


def test_missing_file_is_a_spec_error(tmp_path):
    with pytest.raises(S.SpecError, match="file not found"):
        S.load(tmp_path / "nope.toml")
