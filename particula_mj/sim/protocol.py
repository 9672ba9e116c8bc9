"""Pour / rest / cement / shake / press schedules: PackSpec -> Pack on the CPU.

:func:`build_pack` is the main job. Per layer: add the layer's grains (parked), release them
above the pile (:mod:`.deposit`), let them come to rest (:mod:`.settle`), then cement or
remove them if the layer asks. The 'dense' and 'compacted' protocols then shake the container
until the interior solid fraction stops rising and (compacted) press the pack with the lid; see
:mod:`.compaction`. Finally the contacts are computed with every grain awake and the pack is
checked: at rest, inside the container, supported (:mod:`.assemble`).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np

from ..errors import LayerNotSettled
from ..pack import Pack
from ..plan.population import plan_population
from ..spec import Layer, PackSpec
from . import compaction
from .assemble import finish_pack, new_pack_scene, provenance
from .burial import BurialFreezer
from .cpu import STATIC, Simulation
from .deposit import Depositor, pile_top
from .settle import Progress, report, run_until_rest, set_sleep, tick_steps
from .settled_model import reopen_rounds, settle_for_reopening


def pour_layer(sim: Simulation, indices: np.ndarray, layer: Layer, rng: np.random.Generator,
               gravity: float, progress: Progress | None, on_tick=None, after_tick=None) -> dict:
    """Release a layer's grains and let them settle.

    Args:
        on_tick, after_tick: optional callables(sim) run before / after each tick (shaking;
            burial freezing, :mod:`.burial`).

    Returns:
        diagnostics of the layer (release time, settle time, max speed, kinetic energy).
    """
    opts, pop = sim.opts, sim.pop
    radius = pop.radius
    ceiling = sim.layout.wall_height - float(radius.max())
    dep = Depositor(pop.container, radius, indices, opts.deposition_rate, opts.drop_height, ceiling, rng, gravity)
    nstep = tick_steps(opts)
    dt_tick = nstep * opts.timestep
    slow = 0.1 * math.sqrt(gravity * 2 * float(radius[indices].mean()))
    t0 = sim.data.time

    def tick(s: Simulation) -> None:
        set_sleep(s, False)  # sleeping costs a pour more than it saves (see settle.set_sleep)
        if on_tick is not None:
            on_tick(s)

    while not dep.done:
        tick(sim)
        live = sim.live()
        fixed = np.flatnonzero(np.isin(sim.status, STATIC))  # cemented and frozen grains are part of the pile
        ids = np.concatenate([live, fixed])
        pos = np.vstack([sim.qpos(live)[:, :3], sim.final_pose[fixed, :3]])
        speed = np.concatenate([sim.speeds(live), np.zeros(len(fixed))])
        top = pile_top(pos, radius[ids], speed, slow)
        near = pos[:, 2] + radius[ids] > top - 2 * float(radius.max())
        rel = dep.tick(dt_tick, top, pos[near], radius[ids][near])
        if rel is not None:
            sim.release(rel.indices, rel.position, rel.quaternion, rel.velocity)
        sim.step(nstep)
        if after_tick is not None:
            after_tick(sim)
        report(sim, progress, layer.name)
        if sim.data.time - t0 > opts.max_layer_time:
            raise LayerNotSettled(f"layer '{layer.name}': only {len(indices) - len(dep.pending)} of {len(indices)} "
                                  f"grains released after {opts.max_layer_time} s simulated: raise "
                                  f"solver.max_layer_time or solver.deposition_rate")
    release_time = sim.data.time - t0
    diag = run_until_rest(sim, layer.rest_time, opts.max_layer_time, f"layer '{layer.name}'", progress, tick,
                          after_tick)
    set_sleep(sim, True)
    diag["release_time"] = release_time
    return diag


def build_pack(spec: PackSpec, progress: bool | str = False) -> Pack:
    """Build the pack described by ``spec`` with MuJoCo on the CPU.

    Args:
        spec: the pack spec.
        progress: show a progress bar on stderr: True on a terminal only, 'always' also into
            a pipe or file (see :class:`~particula_mj.sim.settle.Progress`).

    Returns:
        The settled pack, with contacts and provenance (timings in ``provenance['wall_time']``).
    """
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
            freezer = None
            if opts.freeze_depth > 0 and during is None:  # shaking while pouring needs every grain live
                freezer = BurialFreezer(opts.freeze_depth, opts.freeze_interval, spec.gravity)
            diag = pour_layer(sim, idx, layer, rng, spec.gravity, bar, during, freezer)
            if freezer is not None:
                diag.update(freezer.diagnostics())
            if shaker is not None and layer.shake in ("after", "both"):
                sim.thaw()
                diag["shake"] = compaction.shake_until_plateau(sim, shaker, spec.shaking, bar)
            if layer.cement:
                sim.cement(idx)
            if layer.disappear:
                sim.remove(idx)
            diag["wall_time"] = time.perf_counter() - t
            layers.append(diag)
            wall[f"layer{k}"] = diag["wall_time"]
        lid_state = None
        t = time.perf_counter()
        sim.thaw()  # shaking and pressing move the whole pack; the output's contacts need every grain
        wall["thaw"] = time.perf_counter() - t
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
        reopen = settle_for_reopening(sim, reopen_rounds(spec))
        if lid_state is not None:   # the lid where it ended
            lid_state = replace(lid_state, height=compaction.lid_height(sim), force=compaction.lid_contacts(sim)[0])
        wall["reopen"] = time.perf_counter() - t
    finally:
        bar.close()
    t = time.perf_counter()
    prov = provenance(spec, opts, "cpu", layers=layers, reopen=reopen, steps=sim.timer.steps,
                      simulated_time=float(sim.data.time), mujoco_warnings=dict(sim.warnings))
    pack = finish_pack(spec, sim, prov, lid_state)
    wall["contacts"] = time.perf_counter() - t
    wall["mj_step"] = sim.timer.mujoco_s
    wall["total"] = sum(v for k, v in wall.items() if k != "mj_step")
    prov["wall_time"] = wall
    return pack
