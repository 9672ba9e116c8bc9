"""MJX: many realizations of one model stepped together on a GPU (or the CPU).

* :mod:`.checks`: what MJX can simulate (geom pairs, impl='jax' memory);
* :mod:`.backend`: MuJoCo Warp budgets and :class:`~.backend.MjxBatch`, the batched stepper;
* :mod:`.staging`: grains staged on a lattice above the container and released on a schedule;
* :mod:`.pour`: PackSpecs -> packs (``backend='mjx'`` of :mod:`particula_mj.sim.batch`);
* :mod:`.stepper`, :mod:`.protocol`: the whole protocol (beds, shaking, lid) batched;
* :mod:`.toy`: a tiny sphere/mesh box scene for tests and benchmarks.

The names below are loaded on first use; every module but ``pour``'s host side needs only
numpy, mujoco and jax.
"""

from ..._lazy import lazy_exports

_EXPORTS = {
    **dict.fromkeys(("IMPLS", "JAX_JACOBIAN_COPIES", "candidate_pairs", "check_mjx_compatible", "JaxFootprint",
                     "estimate_jax_footprint", "device_memory_bytes", "check_jax_fits"), ".checks"),
    **dict.fromkeys(("WarpBudget", "warp_budget", "BatchResult", "MjxBatch"), ".backend"),
    **dict.fromkeys(("GrainLayout", "grain_layout", "ReleaseSchedule", "world_rngs", "StagedPour", "stage_pour",
                     "grain_poses"), ".staging"),
    **dict.fromkeys(("BudgetOverflow", "SimulationDiverged"), "...errors"),
    **dict.fromkeys(("toy_sphere_box",), ".toy"),
    **dict.fromkeys(("pour_until_rest", "PourResult", "check_batchable", "group_specs", "plan_batch", "BatchPlan",
                     "finish_packs", "run_specs_mjx", "is_plain_pour"), ".pour"),
    **dict.fromkeys(("ProtocolStepper", "ChunkInputs", "Controls"), ".stepper"),
    **dict.fromkeys(("run_protocol", "ProtocolResult", "plan_protocol_batch", "ProtocolPlan", "new_stepper",
                     "finish_protocol_packs", "check_protocol_batchable"), ".protocol"),
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
__all__ = list(_EXPORTS)
