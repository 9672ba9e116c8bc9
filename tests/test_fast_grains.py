"""The fastest-grain diagnostics of benchmarks/gpu/fast_grains.py: which grains it names, and
that stepping on with another iteration cap leaves the model's own cap as it was."""

import sys
from pathlib import Path

import mujoco
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks" / "gpu"))
from dense_study import paper_spec  # noqa: E402
from fast_grains import fastest_grains, step_with_cap  # noqa: E402

from particula_mj.sim.batch import realization_specs  # noqa: E402
from particula_mj.sim.mjx.protocol import new_stepper, plan_protocol_batch  # noqa: E402


def test_the_fastest_grains_are_named_in_order_with_their_contacts_and_the_cap_is_restored():
    plan = plan_protocol_batch(realization_specs(paper_spec("lognormal", 0.2, 30, preset="fast"), 1), "jax")
    stepper = new_stepper(plan, "cpu")
    model, lay = stepper.model, stepper.layout
    d = mujoco.MjData(model)
    d.qpos[:] = plan.staged_qpos[0]
    d.qpos[lay.qposadr[7] + 2] = 0.0                           # grain 7 half into the floor
    d.qvel[lay.dofadr[3]] = 2.0                                # grain 3 fastest, then grain 7
    d.qvel[lay.dofadr[7] + 1] = 1.0
    d.qvel[lay.dofadr[7] + 5] = 4.0                            # spinning about z at 4 rad/s
    mujoco.mj_forward(model, d)
    top = fastest_grains(model, d, lay)
    assert [g["id"] for g in top[:2]] == [3, 7]
    assert np.isclose(top[0]["speed"], 2.0) and np.isclose(top[1]["speed"], 1.0) and np.isclose(top[1]["angular_speed"], 4.0)
    assert np.isclose(top[1]["r_over_median"], lay.rbound[7] / np.median(lay.rbound))
    body7 = lay.body[7]
    n7 = sum(body7 in (model.geom_bodyid[c.geom1], model.geom_bodyid[c.geom2]) for c in d.contact[:d.ncon])
    assert top[1]["contacts"] == n7 >= 1 and top[1]["touches_container"]
    cap = int(model.opt.iterations)
    state = {k: getattr(d, k).copy() for k in ("qpos", "qvel", "act", "qacc_warmstart")}
    rows = step_with_cap(model, state, 3, 0.02, 5, lay)
    assert model.opt.iterations == cap
    assert len(rows) >= 1 and all(r["iterations"] <= 3 for r in rows)
