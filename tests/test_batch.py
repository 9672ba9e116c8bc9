"""Realizations and sweeps on the CPU pool and on a dask LocalCluster."""

import numpy as np
import pytest

from particula_mj import spec as S
from particula_mj.pack import Pack
from particula_mj.sim.batch import SweepTable, realization_seed, realizations, run_specs, sweep


def tiny_spec(**kw):
    # a wide, shallow box: at 40 grains a cube would be three grains wide
    return S.PackSpec(grain_count=120, seed=11, layers=(S.Layer(rest_time=0.1),),
                      container=S.Container(size=(1.0, 1.0, 0.5)), solver=S.SolverSettings(max_layer_time=10.0), **kw)


def test_realization_seeds_are_distinct_and_stable():
    seeds = [realization_seed(11, k) for k in range(5)]
    assert len(set(seeds)) == 5
    assert seeds == [realization_seed(11, k) for k in range(5)]


def test_cpu_and_dask_give_identical_packs(tmp_path):
    cpu = realizations(tiny_spec(), 2, backend="cpu", workers=2, out_dir=str(tmp_path / "cpu"), wall_band=1.0)
    dsk = realizations(tiny_spec(), 2, backend="dask", workers=2, out_dir=str(tmp_path / "dask"), wall_band=1.0)
    assert [s.seed for s in cpu] == [s.seed for s in dsk]
    assert cpu[0].seed != cpu[1].seed
    for a, b in zip(cpu, dsk):
        pa, pb = Pack.load(a.path), Pack.load(b.path)
        np.testing.assert_array_equal(pa.position, pb.position)
        np.testing.assert_array_equal(pa.quaternion, pb.quaternion)
        assert a.porosity_bulk == b.porosity_bulk
    # the two realizations are different packs
    assert not np.allclose(Pack.load(cpu[0].path).position, Pack.load(cpu[1].path).position)


def test_sweep_table_shape_finite_values_and_round_trip(tmp_path):
    table = sweep(tiny_spec(), "layers.0.groups.0.friction", [0.5, 0.7, 0.9], realizations=3, backend="cpu",
                  workers=2, wall_band=0.5)  # a 120-grain pack is ~5 diameters deep
    for m in ("porosity_bulk", "porosity_interior", "coordination_mean"):
        assert table.raw[m].shape == (3, 3)
        assert np.isfinite(table.raw[m]).all()
        st = table.stats(m)
        assert st["mean"].shape == (3,) and np.isfinite(st["ci95"]).all()
    assert ((table.raw["porosity_bulk"] > 0.2) & (table.raw["porosity_bulk"] < 0.8)).all()
    # paired design: the same seeds for every value
    assert (table.seeds == table.seeds[0]).all()
    path = table.save(tmp_path / "sweep.h5")
    again = SweepTable.load(path)
    np.testing.assert_array_equal(again.raw["porosity_bulk"], table.raw["porosity_bulk"])
    assert "friction" in table.format()


def test_bad_backend_is_named():
    with pytest.raises(S.SpecError, match="backend"):
        run_specs([tiny_spec()], backend="gpu")


def test_errors_of_pool_workers_survive_pickling():
    """A worker's exception crosses the process pool by pickle: a SpecError or ContainerFull
    that could not be rebuilt broke the pool ('terminated abruptly') instead."""
    import pickle

    from particula_mj.sim.deposit import ContainerFull
    e = pickle.loads(pickle.dumps(S.SpecError("container.size", (1.0, 1.0, 1.5), "too small")))
    assert (e.field, e.value, e.allowed, str(e)) == ("container.size", (1.0, 1.0, 1.5), "too small",
                                                      "container.size = (1.0, 1.0, 1.5): too small")
    f = pickle.loads(pickle.dumps(ContainerFull(0.12, 0.1)))
    assert "0.12 m" in str(f) and (f.pile_top, f.ceiling) == (0.12, 0.1)



def test_sweep_table_to_dataframe_with_numeric_values():
    raw = {"porosity_bulk": np.array([[0.40, 0.42, 0.44], [0.30, 0.31, np.nan]])}
    table = SweepTable("layers.0.groups.0.friction", (0.1, 0.5), raw, np.array([[7, 8, 9], [7, 8, 9]]))
    df = table.to_dataframe()
    assert list(df.columns) == ["layers.0.groups.0.friction", "porosity_bulk_mean", "porosity_bulk_std",
                                "porosity_bulk_ci95", "porosity_bulk_n"]
    assert df["layers.0.groups.0.friction"].dtype.kind == "f"
    assert df["porosity_bulk_mean"].tolist() == pytest.approx([0.42, 0.305])
    assert df["porosity_bulk_std"].iloc[0] == pytest.approx(0.02)          # ddof 1
    assert df["porosity_bulk_ci95"].iloc[0] == pytest.approx(4.302653 * 0.02 / np.sqrt(3), rel=1e-6)  # t(0.975, 2)
    assert df["porosity_bulk_n"].tolist() == [3, 2]
    long = table.to_dataframe(per_realization=True)
    assert len(long) == 6 and long["seed"].tolist() == [7, 8, 9, 7, 8, 9]
    assert long["layers.0.groups.0.friction"].tolist() == [0.1, 0.1, 0.1, 0.5, 0.5, 0.5]


def test_sweep_stores_command_line_values_as_numbers(monkeypatch):
    from particula_mj.sim import batch

    seen = []

    def fake_run_specs(specs, backend="cpu", **kwargs):
        seen.extend(specs)
        return [batch.Summary(s.seed, s.grain_count, 0.4, 0.35, 5.0, 0.001, 1.0) for s in specs]

    monkeypatch.setattr(batch, "run_specs", fake_run_specs)
    table = sweep(tiny_spec(), "layers.0.groups.0.friction", ["0.3", "1"], realizations=2)
    assert table.values == (0.3, 1) and [s.layers[0].groups[0].friction for s in seen] == [0.3, 0.3, 1.0, 1.0]
    assert table.to_dataframe()["layers.0.groups.0.friction"].tolist() == [0.3, 1.0]
