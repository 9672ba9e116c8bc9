"""Several shape libraries in one MuJoCo Warp batch: one compiled program for a whole sweep.

A study such as porosity against Perlin amplitude has *units* (one amplitude, one size
distribution) whose models share their structure (same bodies, joints, geoms, geom types,
container, actuators) but not their grains' meshes, masses and inertias. Compiled one by one,
each unit is a new program (~80 s at 2500 grains, see docs/mjx.md) and a batch of a few
worlds that leaves the GPU half idle. MuJoCo Warp reads many model fields per world
(``field[world % field.shape[0]]``), the mesh a geom uses (``geom_dataid``) included. So:

1. :func:`merge_plans` takes the units' :class:`~.protocol.ProtocolPlan` s (the same spec but
   for the grains' shape or size settings; equal timestep and lid force; each world keeps its
   unit's fall-speed cap) and
   builds one host model whose mesh assets are every unit's meshes (unit 0's scene plus the
   other units' meshes under the prefix ``u<k>/``; MuJoCo compiles the same vertices the same
   way, so a mesh's frame is the one its own unit's model gives it).
2. :meth:`MergedPlan.world_fields` compares, for every MuJoCo Warp model field with a world
   axis, the units' models: a field that differs between units (masses, inertias, geom
   frames and bounds, the mesh each geom uses, the container servos' gains ...) becomes a
   per-world array (B, ...) taken from the world's own unit; mesh storage comes from the
   merged model. A differing field sized by bodies, geoms, joints, dofs or actuators that
   MuJoCo Warp cannot read per world is refused by name.
3. :class:`~.warp_stepper.WarpProtocolStepper` steps the batch with those arrays
   (:func:`~.protocol.new_stepper` picks it for a merged plan).

World ``w`` of a merged batch belongs to unit ``unit_of[w]``; the worlds of a unit are
contiguous, its own realizations in its own order, so a world's pack is the one its unit's
batch would give (bit for bit on MuJoCo Warp's CPU kernels over a pour; tests/test_mjx_units.py).
MJX's JAX implementation groups collisions
by mesh when it traces, so merging is for ``impl='warp'`` only.

Shapes: U units, B worlds, n grains.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import mujoco
import numpy as np

from .protocol import ProtocolPlan, ProtocolResult

PREFIX = "u{}/"
"""Name prefix of unit k's meshes in the merged model (unit 0 keeps its names)."""
NOT_PER_WORLD = ("stat", "opt__sleep_tolerance", "dof_length")
"""Device-model entries taken from the merged model although units differ: the model's
statistics (mean mass / size, used for default scales and the solver's tolerance scaling,
not per world in MuJoCo Warp), and what only sleeping reads (its tolerance and the dofs'
length scales; a batch does not sleep)."""


@dataclass
class MergedPlan:
    """The plans of U units run as one batch (see the module docstring).

    Attributes:
        units: the U unit plans (each with its own specs, population, CPU simulation).
        unit_of: (B,) unit of each world.
        specs: (B) the worlds' specs, unit after unit.
        mjx_model: host model holding every unit's meshes (unit 0's bodies and options).
        staged_qpos: (B, nq). beds: merged :class:`~.protocol.Bed` s (per-world offsets).
        vcap: (B,) fall-speed cap of each world (its unit's), m/s. shakers: per world, or None.
        column_top: the highest unit column's top, m.
    """

    units: list
    unit_of: np.ndarray
    specs: list
    mjx_model: mujoco.MjModel
    staged_qpos: np.ndarray
    beds: list
    vcap: np.ndarray
    shakers: list | None
    column_top: float

    @property
    def nworld(self) -> int:
        return len(self.specs)

    @property
    def opts(self):
        return self.units[0].opts

    @property
    def pop(self):
        return self.units[0].pop

    @property
    def layout(self):
        return self.units[0].layout

    def unit(self, world: int) -> ProtocolPlan:
        """The plan of world ``world``'s unit."""
        return self.units[int(self.unit_of[world])]

    def worlds_of(self, unit: int) -> np.ndarray:
        """(R,) the worlds of unit ``unit``, in its own realization order."""
        return np.flatnonzero(self.unit_of == unit)

    def world_fields(self) -> dict[str, np.ndarray]:
        """Per-world MuJoCo Warp model arrays, {field: (B, ...) array}, for
        :class:`~.warp_stepper.WarpProtocolStepper` (``world_fields=``); see
        :func:`device_differences`."""
        per_unit = device_differences(self.mjx_model, [u.mjx_model for u in self.units],
                                      [mesh_map(self.mjx_model, u.mjx_model, k) for k, u in enumerate(self.units)])
        return {path: np.ascontiguousarray(v[self.unit_of]) for path, v in per_unit.items()}

    def unit_results(self, result: ProtocolResult) -> list[tuple[ProtocolPlan, ProtocolResult]]:
        """Split a merged batch's result into one (plan, result) per unit, for
        :func:`~.protocol.finish_protocol_packs`."""
        out = []
        for k, plan in enumerate(self.units):
            w = self.worlds_of(k)
            out.append((plan, replace(result, qpos=result.qpos[w], phase=result.phase[w],
                                      worlds=[result.worlds[i] for i in w])))
        return out


def _same_except_grains(a, b) -> bool:
    """Two specs that differ at most by their seed and their grains' shape and size settings."""
    import dataclasses

    def strip(s):
        layers = tuple(replace(layer, groups=tuple(replace(g, shape=None, size=None) for g in layer.groups))
                       for layer in s.layers)
        return dataclasses.replace(s, seed=0, name="", layers=layers)

    return strip(a) == strip(b)


def shared_timestep(specs: list) -> list:
    """The specs with one solver timestep, the smallest their presets give, so that worlds
    which draw their own sizes (each world's smallest grain sets its preset timestep) can share
    a batch: a spec's timestep is made explicit (its solver's other settings follow it as they
    would its preset's); specs that already agree, or that set one, are returned as they are.

    Args:
        specs: the worlds' specs (e.g. ``realization_specs`` of a log-normal pack).
    """
    from ...plan.population import plan_population
    from ..assemble import solver_options

    if all(s.solver.timestep is not None for s in specs):
        return list(specs)
    dts = [solver_options(s, plan_population(s)).timestep for s in specs]
    dt = min(dts)
    if all(d == dt for d in dts):
        return list(specs)
    return [replace(s, solver=replace(s.solver, timestep=dt)) for s in specs]


def plan_own_worlds(specs: list, impl: str, threads: int | None = None) -> list[ProtocolPlan]:
    """One plan a world, each with the grains its own seed draws (for :func:`merge_plans`):
    the specs get one timestep (:func:`shared_timestep`) and are planned alone
    (:func:`~.protocol.plan_protocol_batch`) in ``threads`` threads (default: one a CPU).
    MuJoCo's compile, over half of a 2500-grain plan, releases the GIL, and a plan is a
    function of its own spec alone, so the plans are those made one after another (one after
    another, 16 log-normal 2500-grain plans took 265 s on the GPU host; benchmarks/RESULTS.md).

    Args:
        specs: the worlds' specs (e.g. ``realization_specs`` of one unit), in batch order.
        impl: 'jax' or 'warp'.
        threads: at most this many plans at once (>= 1).
    """
    from concurrent.futures import ThreadPoolExecutor
    import os

    from .protocol import plan_protocol_batch

    if threads is not None and threads < 1:
        raise ValueError(f"threads: {threads!r}; must be an integer >= 1")
    worlds = shared_timestep(list(specs))
    workers = max(1, min(len(worlds), threads or os.cpu_count() or 1))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(lambda s: plan_protocol_batch([s], impl), worlds))


def merge_plans(plans: list[ProtocolPlan]) -> MergedPlan:
    """One batch of every world of ``plans`` (unit after unit).

    Raises:
        ValueError: units whose specs differ by more than the grains' shape/size settings, whose
            models differ in structure, or whose timestep or lid force differ (they are one
            program's constants), or a plan without its MjSpec.
    """
    if not plans:
        raise ValueError("merge_plans needs at least one unit plan")
    first = plans[0]
    for k, p in enumerate(plans):
        if p.mjspec is None:
            raise ValueError(f"unit {k}: its plan has no MjSpec (plan it with plan_protocol_batch)")
        if not _same_except_grains(first.specs[0], p.specs[0]):
            raise ValueError(f"unit {k}: its spec differs from unit 0's by more than the grains' shape and size "
                             "(protocol, container, shaking, lid, counts and materials must be equal)")
        a, b = first.mjx_model.opt.timestep, p.mjx_model.opt.timestep
        if not np.isclose(a, b, rtol=1e-9, atol=0.0):
            raise ValueError(f"unit {k}: timestep {b:.6g} differs from unit 0's {a:.6g}; one batch has one "
                             "timestep (set solver.timestep, e.g. with shared_timestep)")
        for name in ("nq", "nv", "nbody", "ngeom", "nu", "na", "njnt"):
            if getattr(p.mjx_model, name) != getattr(first.mjx_model, name):
                raise ValueError(f"unit {k}: model {name} = {getattr(p.mjx_model, name)} differs from unit 0's "
                                 f"{getattr(first.mjx_model, name)}")
        if not np.array_equal(p.mjx_model.geom_type, first.mjx_model.geom_type):
            raise ValueError(f"unit {k}: its geom types differ from unit 0's (one batch has one collision table)")
        if p.mjx_model.nu and not np.allclose(p.mjx_model.actuator_biasprm[:, :3][_lid(p)],
                                              first.mjx_model.actuator_biasprm[:, :3][_lid(first)]):
            raise ValueError(f"unit {k}: its lid force differs from unit 0's (the lid's damping is one constant)")
    merged = first.mjspec.copy()
    for k, p in enumerate(plans[1:], start=1):
        for mesh in p.mjspec.meshes:
            merged.add_mesh(name=PREFIX.format(k) + mesh.name, uservert=list(mesh.uservert))
    model = merged.compile()
    model.opt.enableflags = first.mjx_model.opt.enableflags
    model.opt.cone = first.mjx_model.opt.cone
    model.actuator_biasprm[:] = first.mjx_model.actuator_biasprm
    unit_of = np.concatenate([np.full(p.nworld, k) for k, p in enumerate(plans)])
    beds = []
    for b, bed in enumerate(first.beds):
        parts = [p.beds[b] for p in plans]
        if any(not np.array_equal(x.grains, bed.grains) for x in parts):
            raise ValueError(f"bed {b}: its grains differ between units")
        beds.append(replace(bed, offset=np.concatenate([x.offset for x in parts]),
                            fall_steps=max(x.fall_steps for x in parts)))
    shakers = None if first.shakers is None else [s for p in plans for s in p.shakers]
    return MergedPlan(list(plans), unit_of, [s for p in plans for s in p.specs], model,
                      np.concatenate([p.staged_qpos for p in plans]), beds,
                      np.concatenate([np.full(p.nworld, float(p.vcap)) for p in plans]), shakers,
                      max(p.column_top for p in plans))


def _lid(plan) -> np.ndarray:
    a = mujoco.mj_name2id(plan.mjx_model, mujoco.mjtObj.mjOBJ_ACTUATOR, "lid")
    return np.array([a] if a >= 0 else [], int)


def mesh_map(merged: mujoco.MjModel, unit_model: mujoco.MjModel, k: int) -> np.ndarray:
    """(ngeom,) the merged model's mesh id for each geom of unit ``k``'s model (-1: no mesh)."""
    out = np.full(unit_model.ngeom, -1, np.int32)
    for g in np.flatnonzero(np.asarray(unit_model.geom_type) == int(mujoco.mjtGeom.mjGEOM_MESH)):
        name = mujoco.mj_id2name(unit_model, mujoco.mjtObj.mjOBJ_MESH, int(unit_model.geom_dataid[g]))
        mid = mujoco.mj_name2id(merged, mujoco.mjtObj.mjOBJ_MESH, (PREFIX.format(k) if k else "") + name)
        if mid < 0:
            raise ValueError(f"unit {k}: mesh '{name}' is missing from the merged model")
        out[g] = mid
    return out


def device_differences(merged: mujoco.MjModel, unit_models: list, dataids: list) -> dict[str, np.ndarray]:
    """Which MuJoCo Warp model arrays differ between the units, as (U, ...) stacks.

    MuJoCo Warp's ``put_model`` copies most Model fields from the MjModel attribute of the same
    name (reshaped in C order); its own derived arrays depend on the model's structure, which
    the units share (``tests/test_mjx_units.py`` checks this against ``put_model`` itself). So
    each per-world field (array spec starting with the world axis ``*``) is compared between
    the units' MjModels; one that differs is stacked. Fields sized by meshes (and other
    assets) are storage, the merged model's; what only sleeping reads and the statistics are
    shared (:data:`NOT_PER_WORLD`).

    Returns:
        {MuJoCo Warp Model field: (U, ...) array, its per-world shape}, ``geom_dataid`` always
        included (``dataids``: each unit's geom -> merged mesh id).

    Raises:
        ValueError: a field sized by bodies, geoms, joints, dofs or actuators differs between
            units but MuJoCo Warp has no per-world copy of it.
    """
    import dataclasses

    from mujoco.mjx.third_party.mujoco_warp._src import types as warp_types

    structural = ("nbody", "ngeom", "njnt", "nv", "nq", "nu", "na", "nsite")
    out: dict[str, np.ndarray] = {"geom_dataid": np.stack(dataids).astype(np.int32)}
    for f in dataclasses.fields(warp_types.Model):
        shape = getattr(f.type, "shape", None)
        name = f.name
        if not shape or name == "geom_dataid" or name.startswith(NOT_PER_WORLD) or not hasattr(unit_models[0], name):
            continue
        vals = [np.asarray(getattr(m, name)) for m in unit_models]
        if all(v.shape == vals[0].shape and np.array_equal(v, vals[0]) for v in vals):
            continue
        if shape[0] != "*":
            if any(d in structural for d in shape):
                raise ValueError(f"model field '{name}' differs between units and MuJoCo Warp has no per-world "
                                 "copy of it: these units cannot share a batch")
            continue                                   # asset storage: the merged model holds every unit's
        tail = tuple(np.asarray(getattr(merged, name)).shape)
        out[name] = np.stack([v.reshape(tail) for v in vals])
    return out


__all__ = ["MergedPlan", "merge_plans", "plan_own_worlds", "shared_timestep", "mesh_map", "device_differences"]
