"""Helpers of the GPU study's rows (benchmarks/gpu/dense_study.py): the per-pack contact depths
(``contact_depths``), which its rows and the CPU twins' carry to compare how deep each
backend's contacts are, how a unit's grains were drawn (``grain_draws``), which keeps a
resumed study from mixing worlds with their own grains and worlds sharing a library, and the
worlds' rest-rule traces as one array (``speed_traces``)."""

import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks" / "gpu"))
from dense_study import contact_depths, grain_draws, speed_traces  # noqa: E402

from particula_mj.analysis.synthetic import sphere_pack  # noqa: E402
from particula_mj.pack import CONTAINER_ID, Contacts  # noqa: E402


def pack_with_contacts(pairs, distance):
    """Three spheres of 10, 20 and 40 mm with the given contacts (pairs (k, 2), gaps (k,), m)."""
    pack = sphere_pack([[0.0, 0.0, 0.005], [0.03, 0.0, 0.01], [0.09, 0.0, 0.02]], [0.01, 0.02, 0.04])
    k = len(pairs)
    contacts = Contacts(np.asarray(pairs, int).reshape(k, 2), np.zeros((k, 3)), np.tile([0.0, 0.0, 1.0], (k, 1)),
                        np.ones(k), np.zeros(k), np.asarray(distance, float))
    return replace(pack, contacts=contacts)


def test_depths_are_over_the_smaller_grain_and_leave_out_walls_and_gaps():
    # grain pairs 0-1 (smaller 10 mm) 1 mm deep, 1-2 (smaller 20 mm) 0.5 mm deep; a wall
    # contact 5 mm deep and a grain pair 1 mm apart must not count
    pack = pack_with_contacts([[0, 1], [1, 2], [2, CONTAINER_ID], [0, 2]], [-0.001, -0.0005, -0.005, 0.001])
    out = contact_depths(pack)
    assert out["overlapping_contacts"] == 2
    assert math.isclose(out["mean_pen_over_d"], (0.1 + 0.025) / 2, rel_tol=1e-12)
    assert math.isclose(out["median_pen_over_d"], (0.1 + 0.025) / 2, rel_tol=1e-12)


def test_no_overlapping_grain_pair_gives_nan():
    out = contact_depths(pack_with_contacts([[0, CONTAINER_ID]], [-0.002]))
    assert out["overlapping_contacts"] == 0
    assert math.isnan(out["mean_pen_over_d"]) and math.isnan(out["median_pen_over_d"])


def test_grain_draws_tell_own_grains_from_a_shared_library():
    rows = [{"kind": "lognormal", "amplitude": "1.0", "seed": s, "library_seed": s} for s in ("7", "8")]
    rows += [{"kind": "lognormal", "amplitude": "0.0", "seed": s, "library_seed": "7"} for s in ("7", "8")]
    rows += [{"kind": "monodisperse", "amplitude": "0.2", "seed": "7", "library_seed": "7"}]   # one world: either
    assert grain_draws(rows) == {("lognormal", 1.0): True, ("lognormal", 0.0): False}


def test_speed_traces_keep_each_worlds_chunks_and_pad_the_shorter_with_nan():
    worlds = [{"speed_trace": [(0.05, 1.0, math.inf), (0.1, 0.5, 0.25)]}, {"speed_trace": [(0.05, 2.0, math.inf)]},
              {"speed_trace": []}]
    out = speed_traces(worlds)
    assert out.shape == (3, 2, 3) and out.dtype == np.float32
    np.testing.assert_array_equal(out[0], np.float32([[0.05, 1.0, np.inf], [0.1, 0.5, 0.25]]))
    np.testing.assert_array_equal(out[1, 0], np.float32([0.05, 2.0, np.inf]))
    assert np.isnan(out[1, 1]).all() and np.isnan(out[2]).all()


def test_a_study_refuses_to_resume_a_csv_made_with_another_iteration_cap(tmp_path):
    import subprocess

    csv_path = tmp_path / "study.csv"
    csv_path.write_text("kind,amplitude,grains,world,seed,library_seed,batch,preset,timestep,iterations,status\n"
                        "lognormal,0.0,30,0,1,1,2,balanced,0.0005,50,ok\n")
    script = Path(__file__).resolve().parents[1] / "benchmarks" / "gpu" / "dense_study.py"
    run = subprocess.run([sys.executable, str(script), "--study", "--quick", "--impl", "jax", "--preset", "balanced",
                          "--out", str(tmp_path / "out"), "--resume", str(csv_path), "--iterations", "200",
                          "--budget-s", "60", "--workers", "1"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 2
    assert run.stderr.strip().splitlines() == [f"dense_study.py: --resume {csv_path}: has rows with solver iterations "
                                               "[50], not this run's 200; resume a CSV made with the same cap"]
    assert not (tmp_path / "out" / "study.csv").exists()


def test_the_papers_spec_takes_another_iteration_cap():
    from dense_study import paper_spec

    from particula_mj.plan.presets import PRESETS

    assert paper_spec("lognormal", 0.2, 30, preset="balanced").solver.iterations is None   # the preset's
    assert PRESETS["balanced"].iterations == 50
    assert paper_spec("lognormal", 0.2, 30, preset="balanced", iterations=200).solver.iterations == 200


def test_a_cpu_twin_takes_the_cap_and_records_each_rest_phase_and_rattle(monkeypatch):
    import argparse

    import particula_mj.sim.protocol as protocol
    from particula_mj.sim.settle import warn_if_violent_rattle

    from cpu_twin import unit_spec
    from dense_study import cpu_pack, rest_phases

    args = argparse.Namespace(kind="lognormal", amplitude=1.0, grains=40, preset="fast", iterations=80)
    spec = unit_spec(args)
    assert spec.solver.iterations == 80 and spec.solver.threads == 1
    assert unit_spec(argparse.Namespace(**{**vars(args), "iterations": None})).solver.iterations is None
    build = protocol.build_pack

    def build_with_a_rattle(spec):
        warn_if_violent_rattle("layer 'x'", 0.001, 0.5, 0.003)        # 167 settle speeds: warns
        warn_if_violent_rattle("layer 'y'", 0.001, 0.05, 0.003)       # 17: does not
        return build(spec)

    monkeypatch.setattr(protocol, "build_pack", build_with_a_rattle)
    row = cpu_pack(spec)
    assert row["status"] == "ok" and row["steps"] > 0
    assert row["rattles"] == ["layer 'x'"]
    names = [p[0] for p in row["rest_phases"]]
    assert names == ["layer 0", "settling after shaking"]
    assert all(t > 0 and v >= 0 for _, t, v, _ in row["rest_phases"])
    layers = [{"time": 1.5, "max_speed": 0.2, "quenched_after": 2.0, "release_time": 1.0},
              {"protocol_shake": {"time": 1.0, "settle": {"time": 0.4, "max_speed": 0.01, "quenched_after": None}}},
              {"press": {"force": 1.0}}]
    assert rest_phases(layers) == [("layer 0", 1.5, 0.2, 2.0), ("settling after shaking", 0.4, 0.01, None)]
