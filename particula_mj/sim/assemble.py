"""From a plan to a scene, and from a simulation's final state to a checked Pack.

Shared by the CPU protocol (:mod:`.protocol`) and the MJX batches (:mod:`.mjx.pour`):

* :func:`new_pack_scene`: solver options and the empty scene (container, lid, shaker);
* :func:`assemble_pack`: the final state as a :class:`~particula_mj.pack.Pack`;
* :func:`check_pack`: every grain inside the container; supported grains, deepest contact;
* :func:`provenance`: the one builder of a pack's provenance (seed, versions, solver, spec).
"""

from __future__ import annotations

import math
from dataclasses import replace

import mujoco
import numpy as np

from .. import __version__
from ..container import inside_container
from ..errors import RunFailed
from ..grains.metrics import sphericity
from ..grains.solid import collided_solid
from ..pack import LidState, Pack
from ..plan.population import Population
from ..plan.presets import SolverOptions, resolve_solver
from ..scene import builder
from ..spec import PackSpec, dumps
from . import compaction
from .cpu import CEMENTED, REMOVED, Simulation
from .settled_model import settled_model_xml


def solver_options(spec: PackSpec, pop: Population) -> SolverOptions:
    """The spec's solver settings filled from its preset for this population: its smallest
    grain, and a lid's pressure (which shortens the timestep) where the spec uses a lid."""
    return resolve_solver(spec.solver, float(pop.diameter.min()), spec.gravity,
                          pressure=spec.lid.pressure if spec.uses_lid else 0.0, density=float(pop.density.min()))


def new_pack_scene(spec: PackSpec, pop: Population):
    """The solver options and the empty scene (container, lid, shaker; no grains yet) that
    :func:`~.protocol.build_pack` pours ``pop`` into: a lid and a shaker only where the spec
    uses them, and a lid's pressure (its force cap in height mode) shortening the timestep (see
    :func:`~particula_mj.plan.presets.resolve_solver`).

    Returns:
        (SolverOptions, SceneLayout, MjSpec, Shaker or None).
    """
    opts = solver_options(spec, pop)
    layout = builder.scene_layout(pop, opts.drop_height, spec.uses_lid)
    mjs = builder.new_scene(pop, opts, spec.gravity, spec.shaking if spec.uses_shaker else None,
                            spec.lid if spec.uses_lid else None, layout)
    shaker = compaction.Shaker.attach(mjs, spec.shaking, pop, opts, spec.seed) if spec.uses_shaker else None
    return opts, layout, mjs, shaker


def provenance(spec: PackSpec, opts: SolverOptions, backend: str, **extra) -> dict:
    """A pack's provenance: seed, package versions, the solver options, the spec as TOML, the
    backend ('cpu' or 'mjx'), then ``extra`` (per-layer diagnostics, steps, batch details)."""
    return {"seed": spec.seed, "particula_mj": __version__, "mujoco": mujoco.__version__, "numpy": np.__version__,
            "solver": opts.to_dict(), "spec_toml": dumps(spec), "backend": backend, **extra}


def _shape_table(pop: Population) -> dict[str, np.ndarray]:
    """Per unit shape, the collided solid's area, sphericity, principal axes and unit-density
    inertia (:func:`~particula_mj.grains.solid.collided_solid`)."""
    solids = [collided_solid(g) for g in pop.shapes]
    return {"area": np.array([s.area for s in solids]),
            "sphericity": np.array([sphericity(s.volume, s.area) for s in solids]),
            "principal_axes": np.array([s.principal_axes for s in solids]),
            "inertia": np.array([s.inertia for s in solids])}


def container_as_filled(spec: PackSpec, sim: Simulation, poses: np.ndarray) -> tuple:
    """The container as reported: an auto-sized container whose pile rose above the estimated
    height is reported up to the pile's top (the simulated walls are taller), with a note."""
    c = sim.pop.container
    active = sim.status != REMOVED
    top = float(np.max(poses[active, 2] + sim.pop.radius[active])) if active.any() else 0.0
    if spec.container.auto_size and top > c.size[2]:
        note = (f"auto-sized container height raised from {c.size[2]:.4g} m to the pile top {top:.4g} m "
                f"(estimated_porosity {spec.container.estimated_porosity} was too low for this pack)")
        return replace(c, size=(c.size[0], c.size[1], top)), note
    return c, None


def assemble_pack(spec: PackSpec, sim: Simulation, provenance: dict, lid: LidState | None) -> Pack:
    """Collect the final state into a Pack."""
    pop = sim.pop
    poses = sim.poses()
    container, note = container_as_filled(spec, sim, poses)
    if note:
        provenance.setdefault("notes", []).append(note)
    table = _shape_table(pop)
    volume = pop.volume
    contacts = sim.contacts()
    return Pack(
        spec=spec, shapes=pop.shapes, shape_id=pop.shape_id.copy(), scale=pop.diameter.copy(),
        position=poses[:, :3].copy(), quaternion=poses[:, 3:].copy(), layer=pop.layer.copy(),
        group=pop.group.copy(), group_names=pop.group_names, density=pop.density.copy(), volume=volume,
        area=table["area"][pop.shape_id] * pop.diameter ** 2, sphericity=table["sphericity"][pop.shape_id],
        equivalent_diameter=np.cbrt(6 * volume / math.pi), mass=pop.density * volume,
        principal_axes=table["principal_axes"][pop.shape_id] * pop.diameter[:, None],
        inertia=table["inertia"][pop.shape_id] * (pop.density * pop.diameter ** 5)[:, None, None],
        active=sim.status != REMOVED, cemented=sim.status == CEMENTED, contacts=contacts, container=container,
        lid=lid, model_xml=settled_model_xml(sim), provenance=provenance)


SUPPORT_GAP = 1e-3
"""A grain without a contact whose gap to a neighbour, a wall or the lid is at most this
fraction of its diameter is supported all the same: a grain resting on the floor or on
another grain jitters about a small overlap, and where the pack ends with small grains asleep
(MuJoCo's sleeping, backend 'cpu') some are a fraction of a micrometre clear of their support
(0.008-0.76 um for 58 of 2500 log-normal Perlin grains; stepped on, they are back in contact:
benchmarks/RESULTS.md, "the grains touching nothing"). 1e-3 d is 10 um for a 1 cm grain,
which a free fall closes in 1.4 ms."""


def grains_without_contact(contacts, moving: np.ndarray) -> np.ndarray:
    """Ids of the grains flagged in ``moving`` (n,) that appear in no pair of ``contacts``."""
    touched = np.zeros(len(moving), bool)
    touched[contacts.pairs[contacts.pairs >= 0]] = True
    return np.flatnonzero(moving & ~touched)


def check_pack(pack: Pack, radius: np.ndarray, gaps=None) -> dict:
    """Final checks: every grain inside the container, and supported (touching something).

    Args:
        pack: the assembled pack (its ``contacts`` at the final state).
        radius: (n,) bounding radius of each grain, m.
        gaps: ``gaps(indices, cap) -> (k,)`` distances, m (:meth:`.cpu.Simulation.gaps` at the
            final state): a grain without a contact is supported when its gap is at most
            :data:`SUPPORT_GAP` of its diameter; None: every grain without a contact counts
            as unsupported.

    Returns:
        'unsupported_grains' (moving grains with no contact and no support within the gap),
        'grains_without_contact' (moving grains with no contact at the final instant),
        'max_penetration' (deepest contact, m).

    Raises:
        RunFailed: a grain ended outside the container.
    """
    c = pack.container
    inside = inside_container(c, pack.position, radius, tol=1e-6)
    below_top = pack.position[:, 2] <= c.size[2]
    bad = np.flatnonzero(~(inside & below_top) & pack.active)
    if len(bad):
        i = int(bad[0])
        raise RunFailed(f"{len(bad)} grain(s) ended outside the container, e.g. grain {i} at "
                        f"{np.round(pack.position[i], 5).tolist()} m (container {c.kind} {c.size} m): "
                        f"enlarge container.size or set container.auto_size = true")
    alone = grains_without_contact(pack.contacts, pack.active & ~pack.cemented)
    unsupported = len(alone)
    if gaps is not None and len(alone):
        cap = 2 * SUPPORT_GAP * float(pack.scale[alone].max())
        unsupported = int((gaps(alone, cap) > SUPPORT_GAP * pack.scale[alone]).sum())
    pen = -pack.contacts.distance.min() if len(pack.contacts) else 0.0
    return {"unsupported_grains": unsupported, "grains_without_contact": int(len(alone)),
            "max_penetration": float(max(pen, 0.0))}


def finish_pack(spec: PackSpec, sim: Simulation, prov: dict, lid: LidState | None = None) -> Pack:
    """:func:`assemble_pack` then :func:`check_pack`, whose figures join ``prov``."""
    pack = assemble_pack(spec, sim, prov, lid)
    prov.update(check_pack(pack, sim.pop.radius, sim.gaps))
    return pack


__all__ = ["SUPPORT_GAP", "new_pack_scene", "provenance", "container_as_filled", "assemble_pack", "grains_without_contact", "check_pack",
           "finish_pack"]
