"""Checks shared by the physics tests: containment on the grains' collided solids against the
walls MuJoCo simulated, and rest from the grains' force balance (both can fail on a pack that
the simulation itself accepted)."""

import mujoco
import numpy as np

from particula_mj.analysis import container_excursion, force_balance
from particula_mj.analysis.raster import pack_solids

CONTAINMENT_TOLERANCE = 1e-3
"""Slack beyond the deepest simulated contact, in the smallest grain's diameter: a shaken
container rests on its servos slightly off its home pose under the pack's weight, while the
pack is reported in the world frame (measured 1.3e-4 d on 700 shaken spheres; 0 on static
containers, where the deepest wall contact equals the excursion to float rounding)."""
BALANCE_TOLERANCE = 0.2
"""Largest force imbalance of a resting grain, in its weight, beyond what its tangential
forces can carry: the solver stops at a tolerance, so contact forces balance weights only to
a few percent (worst grain measured 0.02-0.11 on poured spheres, ellipsoids and Perlin grains
and shaken frictionless spheres, median 0.01 frictionless); a grain in flight has 1."""


def wall_top(pack) -> float:
    """Height of the side walls in the simulated scene (the stored model's wall geoms), m."""
    m = mujoco.MjModel.from_xml_string(pack.model_xml)
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    walls = [i for i in range(m.ngeom) if m.geom(i).name.startswith("wall") and m.geom(i).name != "wall0"]
    return float(max(d.geom_xpos[i, 2] + m.geom_size[i, 2] for i in walls))


def assert_contained(pack) -> dict:
    """No point of an active grain's collided solid past a wall or under the floor by more than
    the deepest simulated contact (+ CONTAINMENT_TOLERANCE), and none above the walls' top."""
    sol = pack_solids(pack)
    out = container_excursion(pack, sol)
    pen = pack.provenance["max_penetration"]
    worst = int(np.argmax(out))
    assert out.max() <= pen + CONTAINMENT_TOLERANCE * float(pack.scale.min()), (
        f"grain {sol.index[worst]} reaches {out[worst]:.3g} m through the container (deepest contact {pen:.3g} m)")
    top = wall_top(pack)
    assert sol.upper[:, 2].max() < top
    return {"excursion": float(out.max()), "penetration": pen, "wall_top": top, "grain_top": float(sol.upper[:, 2].max())}


def assert_balanced(pack) -> dict:
    """Every live grain's contact forces balance its weight up to what its tangential forces
    can carry (+ BALANCE_TOLERANCE of its weight)."""
    fb = force_balance(pack)
    excess = np.nan_to_num(fb["excess"], nan=-np.inf)
    worst = int(np.argmax(excess))
    assert excess[worst] <= BALANCE_TOLERANCE, (
        f"grain {worst} is unbalanced by {fb['residual'][worst]:.3f} of its weight "
        f"(friction carries at most {fb['friction'][worst]:.3f})")
    return {"max_excess": float(excess[worst]), "median_residual": float(np.nanmedian(fb["residual"]))}


def grain_qpos_adr(m: mujoco.MjModel, n: int) -> tuple[list[int], np.ndarray]:
    """The bodies of a pack model's grains ``grain0`` .. ``grain{n-1}`` and their free joints'
    qpos addresses, (n,)."""
    bodies = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"grain{i}") for i in range(n)]
    return bodies, np.array([m.jnt_qposadr[m.body_jntadr[b]] for b in bodies])


def grain_positions(d: mujoco.MjData, adr: np.ndarray) -> np.ndarray:
    """(n, 3) the grains' positions at qpos addresses ``adr``, m."""
    return d.qpos[adr[:, None] + np.arange(3)]


def stepped_shift(m: mujoco.MjModel, d: mujoco.MjData, adr: np.ndarray, scale: np.ndarray,
                  seconds: float) -> np.ndarray:
    """(n, 3) each grain's displacement over its diameter ``scale`` (n,) while ``d`` is stepped
    ``seconds`` of simulated time."""
    p0 = grain_positions(d, adr).copy()
    mujoco.mj_step(m, d, nstep=int(round(seconds / m.opt.timestep)))
    return (grain_positions(d, adr) - p0) / scale[:, None]
