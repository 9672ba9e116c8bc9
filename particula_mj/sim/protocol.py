"""Pour / rest / cement / shake / press schedules: PackSpec -> Pack on the CPU.

:func:`build_pack` is the main job. Per layer: add the layer's grains (parked), release them
above the pile (:mod:`.deposit`), let them come to rest, then cement or remove them if the
layer asks. The 'dense' and 'compacted' protocols then shake the container until the
interior solid fraction stops rising and (compacted) press the pack with the lid; see
:mod:`.compaction`. Finally the contacts are computed with every grain awake and the pack is
checked: at rest, inside the container, supported.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, replace

import mujoco
import numpy as np

from .. import __version__
from ..errors import LayerNotSettled, RunFailed
from ..grains.metrics import sphericity
from ..grains.solid import collided_solid
from ..pack import LidState, Pack
from ..scene import builder
from ..spec import Layer, PackSpec, dumps
from .cpu import CEMENTED, RELEASED, Simulation
from .deposit import Depositor, inside_container, pile_top
from .settled_model import settle_for_reopening, settled_model_xml
from ..plan.population import Population, plan_population
from ..plan.presets import SolverOptions, resolve_solver

TICK_SECONDS = 0.01
"""Simulated time between release/settle checks, s."""
SETTLE_CHECKS = 3
"""Consecutive checks below the settle speed that count as 'at rest'."""


@dataclass
class Progress:
    """A tqdm bar over released grains (silent when disabled or not on a terminal)."""

    total: int
    enabled: bool

    def __post_init__(self):
        self.bar = None
        if self.enabled and sys.stderr.isatty():
            from tqdm import tqdm

            self.bar = tqdm(total=self.total, unit="grain", desc="pouring", leave=False, file=sys.stderr)

    def update(self, released: int, sim_time: float, energy: float, phase: str) -> None:
        if self.bar is not None:
            self.bar.n = released
            self.bar.set_description(phase)
            self.bar.set_postfix_str(f"t={sim_time:.2f}s KE={energy:.2e}J", refresh=False)
            self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _tick_steps(opts: SolverOptions) -> int:
    return max(1, int(round(TICK_SECONDS / opts.timestep)))


def run_until_rest(sim: Simulation, min_time: float, max_time: float, label: str,
                   progress: Progress | None = None, on_tick=None) -> dict:
    """Step until every live grain is slower than the settle speed for SETTLE_CHECKS checks
    (and at least ``min_time`` s have passed).

    Args:
        on_tick: optional callable(sim) run before each tick (shaking, lid control...).

    Returns:
        diagnostics: simulated time, final max speed, kinetic energy.

    Raises:
        LayerNotSettled: after ``max_time`` simulated seconds.
    """
    nstep = _tick_steps(sim.opts)
    t0 = sim.data.time
    calm = 0
    while True:
        if on_tick is not None:
            on_tick(sim)
        sim.step(nstep)
        live = sim.live()
        vmax = float(sim.speeds(live).max()) if len(live) else 0.0
        calm = calm + 1 if vmax < sim.opts.settle_speed else 0
        elapsed = sim.data.time - t0
        if progress is not None:
            progress.update(int((sim.status >= RELEASED).sum()), sim.data.time, sim.kinetic_energy(), label)
        if calm >= SETTLE_CHECKS and elapsed >= min_time:
            return {"time": elapsed, "max_speed": vmax, "kinetic_energy": sim.kinetic_energy()}
        if elapsed > max_time:
            raise LayerNotSettled(
                f"{label}: not at rest after {elapsed:.2f} s simulated (fastest grain {vmax:.3g} m/s, settle speed "
                f"{sim.opts.settle_speed:.3g} m/s): raise solver.max_layer_time, or use preset 'accurate' / a "
                f"smaller solver.timestep if grains keep jittering")


def pour_layer(sim: Simulation, indices: np.ndarray, layer: Layer, rng: np.random.Generator,
               gravity: float, progress: Progress | None, on_tick=None) -> dict:
    """Release a layer's grains and let them settle.

    Returns:
        diagnostics of the layer (release time, settle time, max speed, kinetic energy).
    """
    opts, pop = sim.opts, sim.pop
    radius = pop.radius
    ceiling = sim.layout.wall_height - float(radius.max())
    dep = Depositor(pop.container, radius, indices, opts.deposition_rate, opts.drop_height, ceiling, rng, gravity)
    nstep = _tick_steps(opts)
    dt_tick = nstep * opts.timestep
    slow = 0.1 * math.sqrt(gravity * 2 * float(radius[indices].mean()))
    t0 = sim.data.time
    while not dep.done:
        if on_tick is not None:
            on_tick(sim)
        live = sim.live()
        fixed = np.flatnonzero(sim.status == CEMENTED)  # cemented grains are part of the pile
        ids = np.concatenate([live, fixed])
        pos = np.vstack([sim.qpos(live)[:, :3], sim.final_pose[fixed, :3]])
        speed = np.concatenate([sim.speeds(live), np.zeros(len(fixed))])
        top = pile_top(pos, radius[ids], speed, slow)
        near = pos[:, 2] + radius[ids] > top - 2 * float(radius.max())
        rel = dep.tick(dt_tick, top, pos[near], radius[ids][near])
        if rel is not None:
            sim.release(rel.indices, rel.position, rel.quaternion, rel.velocity)
        sim.step(nstep)
        if progress is not None:
            progress.update(int((sim.status >= RELEASED).sum()), sim.data.time, sim.kinetic_energy(), layer.name)
        if sim.data.time - t0 > opts.max_layer_time:
            raise LayerNotSettled(f"layer '{layer.name}': only {len(indices) - len(dep.pending)} of {len(indices)} "
                                  f"grains released after {opts.max_layer_time} s simulated: raise "
                                  f"solver.max_layer_time or solver.deposition_rate")
    release_time = sim.data.time - t0
    diag = run_until_rest(sim, layer.rest_time, opts.max_layer_time, f"layer '{layer.name}'", progress, on_tick)
    diag["release_time"] = release_time
    return diag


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
    active = sim.status != 4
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
        active=sim.status != 4, cemented=sim.status == 3, contacts=contacts, container=container,
        lid=lid, model_xml=settled_model_xml(sim), provenance=provenance)


def check_pack(pack: Pack, radius: np.ndarray) -> dict:
    """Final checks: every grain inside the container, and supported (touching something).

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
    touched = np.zeros(pack.n, bool)
    pairs = pack.contacts.pairs
    touched[pairs[pairs >= 0]] = True
    moving = pack.active & ~pack.cemented
    pen = -pack.contacts.distance.min() if len(pack.contacts) else 0.0
    return {"unsupported_grains": int((moving & ~touched).sum()), "max_penetration": float(max(pen, 0.0))}


def new_pack_scene(spec: PackSpec, pop: Population):
    """The solver options and the empty scene (container, lid, shaker; no grains yet) that
    :func:`build_pack` pours ``pop`` into: a lid and a shaker only where the spec uses them,
    and a lid's pressure (its force cap in height mode) shortening the timestep (see
    :func:`~particula_mj.plan.presets.resolve_solver`).

    Returns:
        (SolverOptions, SceneLayout, MjSpec, Shaker or None).
    """
    from . import compaction

    opts = resolve_solver(spec.solver, float(pop.diameter.min()), spec.gravity,
                          pressure=spec.lid.pressure if spec.uses_lid else 0.0, density=float(pop.density.min()))
    layout = builder.scene_layout(pop, opts.drop_height, spec.uses_lid)
    mjs = builder.new_scene(pop, opts, spec.gravity, spec.shaking if spec.uses_shaker else None,
                            spec.lid if spec.uses_lid else None, layout)
    shaker = compaction.Shaker.attach(mjs, spec.shaking, pop, opts, spec.seed) if spec.uses_shaker else None
    return opts, layout, mjs, shaker


def build_pack(spec: PackSpec, progress: bool = False) -> Pack:
    """Build the pack described by ``spec`` with MuJoCo on the CPU.

    Args:
        spec: the pack spec.
        progress: show a progress bar (only on a terminal).

    Returns:
        The settled pack, with contacts and provenance (timings in ``provenance['wall_time']``).
    """
    from . import compaction

    wall: dict[str, float] = {}
    t = time.perf_counter()
    pop = plan_population(spec)
    wall["grains"] = time.perf_counter() - t
    t = time.perf_counter()
    opts, layout, mjs, shaker = new_pack_scene(spec, pop)
    sim = Simulation(pop, opts, mjs, layout)
    if shaker is not None:
        shaker.bind(sim)
    wall["scene"] = time.perf_counter() - t
    rng = np.random.default_rng(np.random.SeedSequence([spec.seed, 1]))
    bar = Progress(pop.n, progress)
    layers = []
    try:
        for k, layer in enumerate(spec.layers):
            t = time.perf_counter()
            idx = np.flatnonzero(pop.layer == k)
            if len(idx) == 0:
                continue
            sim.add_layer(idx)
            during = shaker.tick if shaker is not None and layer.shake in ("during", "both") else None
            diag = pour_layer(sim, idx, layer, rng, spec.gravity, bar, during)
            if shaker is not None and layer.shake in ("after", "both"):
                diag["shake"] = compaction.shake_until_plateau(sim, shaker, spec.shaking, bar)
            if layer.cement:
                sim.cement(idx)
            if layer.disappear:
                sim.remove(idx)
            diag["wall_time"] = time.perf_counter() - t
            layers.append(diag)
            wall[f"layer{k}"] = diag["wall_time"]
        lid_state = None
        if spec.protocol in ("dense", "compacted"):
            t = time.perf_counter()
            layers.append({"protocol_shake": compaction.shake_until_plateau(sim, shaker, spec.shaking, bar)})
            wall["shake"] = time.perf_counter() - t
        if spec.uses_lid:
            t = time.perf_counter()
            lid_state, lid_diag = compaction.press(sim, spec.lid, bar)
            layers.append({"press": lid_diag})
            wall["press"] = time.perf_counter() - t
        t = time.perf_counter()     # a state that a re-opened model keeps (sim.settled_model)
        layers.append({"reopen": settle_for_reopening(sim)})
        if lid_state is not None:   # the lid where it ended
            lid_state = replace(lid_state, height=compaction.lid_height(sim), force=compaction.lid_contacts(sim)[0])
        wall["reopen"] = time.perf_counter() - t
    finally:
        bar.close()
    t = time.perf_counter()
    prov = {
        "seed": spec.seed, "particula_mj": __version__, "mujoco": mujoco.__version__,
        "numpy": np.__version__, "solver": opts.to_dict(), "layers": layers, "steps": sim.timer.steps,
        "simulated_time": float(sim.data.time), "mujoco_warnings": dict(sim.warnings),
        "spec_toml": dumps(spec),
    }
    pack = assemble_pack(spec, sim, prov, lid_state)
    prov.update(check_pack(pack, pop.radius))
    wall["contacts"] = time.perf_counter() - t
    wall["mj_step"] = sim.timer.mujoco_s
    wall["total"] = sum(v for k, v in wall.items() if k != "mj_step")
    prov["wall_time"] = wall
    return pack
