"""THE settle loop: step in ticks until every live grain is at rest (pour, shake and press use it).

A tick is :data:`TICK_SECONDS` of simulated time (whole timesteps, :func:`tick_steps`). The
rest test: the live (released, not cemented) grains' rest speed (:mod:`.rest`: the fastest
grain's speed, or, if lower, the fastest grain's mean speed over the tick, or over the last
:data:`QUENCHED_WINDOW_SECONDS` once the phase is damped; it recognises a jammed frictionless
pack jittering in place) below ``solver.settle_speed`` at
:data:`SETTLE_CHECKS` tick ends in a row, and at least ``min_time`` s simulated. A phase may
add its own condition (the lid: still) and hooks before and after each tick (shaking, the lid's
force ramp, a penetration record). :class:`Progress` is the optional terminal bar: released
grains while pouring, the fastest grain against the settle speed while settling.
"""

from __future__ import annotations

import math
import sys
import warnings
from dataclasses import dataclass
from typing import Callable

import mujoco

from ..errors import LayerNotSettled
from ..plan.presets import SolverOptions
from .cpu import RELEASED, Simulation
from .rest import MeanSpeedWindow, rest_speed

TICK_SECONDS = 0.01
"""Simulated time between release/settle checks, s."""
SETTLE_CHECKS = 3
"""Consecutive checks below the settle speed that count as 'at rest'."""
QUENCHED_WINDOW_SECONDS = 0.2
"""Simulated s over which a grain's mean speed (net displacement / time) is taken at a tick
end once a rest phase is damped (the quench; before it, over the tick; fewer s in the first
ticks after it). Damping stops a rocking or bouncing grain within a few of its time constants
(~0.03 s for 1 cm grains), but solver noise keeps some grains of a jammed frictionless pack
rattling in their cages, within ~0.4 mm (0.07 of the grain's diameter; a log-normal Perlin
pack, benchmarks/RESULTS.md "The rest rule once damped"): over one 0.01 s tick that reads as
up to 0.03 m/s, ten times its settle speed, over 0.2 s as at most 0.002 m/s. A grain that
falls, slides or circles moves as fast on average over any interval as at any instant.
Undamped phases keep the one-tick interval, so packs that rest before their quench rest
exactly as before."""
VIOLENT_RATTLE = 20.0
"""A rest phase that ends by the mean speed while its fastest grain moves faster than this
many settle speeds (0.4 sqrt(g d_min) at preset 'balanced': the speed of a fall through 0.08
of the smallest diameter) warns: such a grain is not jittering in its cage but held in
a contact the solver cannot resolve (the ninth session's 2500-grain log-normal Perlin pack:
0.276 m/s, 80 settle speeds, its deepest contact 8 % of d_min)."""


def show_progress(progress: bool | str) -> bool:
    """Whether to draw a bar: ``True`` on a terminal only, ``'always'`` also into a pipe or file."""
    return progress == "always" or (progress is True and sys.stderr.isatty())


@dataclass
class Progress:
    """The terminal bar of a build, on stderr (see :func:`show_progress`).

    While grains are released it counts released grains against the total; while a phase
    settles it shows how far the fastest grain has come down towards the settle speed, on a
    log scale from the first speed of the phase (0 %) to the settle speed (100 %), with both
    speeds in m/s.
    """

    total: int
    enabled: bool | str

    def __post_init__(self):
        self.bar = None
        self._settling: tuple[str, float] | None = None  # (phase, fastest speed when it began)
        if show_progress(self.enabled):
            from tqdm import tqdm

            self.bar = tqdm(total=self.total, unit="grain", desc="pouring", leave=False, file=sys.stderr)

    def update(self, released: int, sim_time: float, energy: float, phase: str) -> None:
        """Grains released so far (pour), or a phase without a settle speed (shaking)."""
        if self.bar is not None:
            self._settling = None
            self.bar.total, self.bar.bar_format = self.total, None
            self.bar.n = released
            self.bar.set_description(phase)
            self.bar.set_postfix_str(f"t={sim_time:.2f}s KE={energy:.2e}J", refresh=False)
            self.bar.refresh()

    def settling(self, phase: str, max_speed: float, settle_speed: float, sim_time: float) -> None:
        """The rest speed (:mod:`.rest`: the fastest live grain, or its mean speed if lower)
        against the settle speed, m/s."""
        if self.bar is None:
            return
        self.bar.set_description(f"{phase}: settling", refresh=False)
        self.bar.set_postfix_str(f"fastest {max_speed:.3g} m/s, settle {settle_speed:.3g} m/s, t={sim_time:.2f}s",
                                 refresh=False)
        if self._settling is None or self._settling[0] != phase:
            self._settling = (phase, max(max_speed, settle_speed))
            self.bar.bar_format = "{l_bar}{bar}| {elapsed}{postfix}"
            self.bar.reset(total=100)
        start = self._settling[1]
        done = 1.0 if max_speed <= settle_speed or start <= settle_speed else \
            math.log(start / max_speed) / math.log(start / settle_speed)
        self.bar.n = int(round(100 * min(max(done, 0.0), 1.0)))
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def set_sleep(sim: Simulation, on: bool) -> None:
    """Switch MuJoCo's island sleeping on (when the solver options allow it) or off.

    Measured on mujoco 4.0.1: a container asleep with its pack does not move when its
    servo targets change (the island stays asleep), so shaking runs with sleeping off;
    switching the flag off wakes every tree, and once it is back on, trees fall asleep
    again by MuJoCo's own test (a shaken 300-grain pack was asleep 0.1 s after shaking).
    A recompile (a new layer, a freeze) restores the flag from the spec.

    Pours run with sleeping off (:func:`~.protocol.pour_layer`): when any tree falls asleep,
    ``mj_advance`` runs the velocity stages and the constraint solver a second time
    (``mj_sleep`` -> ``mj_forwardSkip``), and while grains land, one tree or another falls
    asleep (and is woken again) on about half the steps. Measured on a 1000-sphere pour
    (balanced, one thread): 56 % of steps put a tree to sleep, each such ``mj_advance`` cost
    20 ms against 0.33 ms, a third of the run; with sleeping off the same pour came to rest
    after 1.06 s simulated instead of 1.65 s, in 19 CPU s instead of 51.
    """
    flag = int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    m = sim.model
    if on and sim.opts.sleep:
        m.opt.enableflags |= flag
    else:
        m.opt.enableflags &= ~flag


def tick_steps(opts: SolverOptions) -> int:
    """Timesteps in one tick (at least one)."""
    return max(1, int(round(TICK_SECONDS / opts.timestep)))


def report(sim: Simulation, progress: Progress | None, phase: str) -> None:
    """Update the progress bar (if any) with the released grains, time and kinetic energy."""
    if progress is not None:
        progress.update(int((sim.status >= RELEASED).sum()), sim.data.time, sim.kinetic_energy(), phase)


@dataclass(frozen=True)
class Settled:
    """Outcome of :func:`settle`.

    Attributes:
        at_rest: the rest test passed (False: ``max_time`` ran out).
        time: simulated seconds spent.
        max_speed: fastest live grain at the last tick, m/s.
        mean_speed: fastest live grain's mean speed at the last tick (net displacement over the
            tick, or over up to :data:`QUENCHED_WINDOW_SECONDS` once damped), m/s (inf: a grain
            was released during it).
        quenched_after: simulated s after which the grains' motion was damped (None: never).
    """

    at_rest: bool
    time: float
    max_speed: float
    mean_speed: float = math.inf
    quenched_after: float | None = None


def settle(sim: Simulation, min_time: float, max_time: float, label: str, progress: Progress | None = None,
           on_tick: Callable[[Simulation], None] | None = None,
           after_tick: Callable[[Simulation], None] | None = None,
           still: Callable[[], bool] | None = None, quench_after: float = math.inf) -> Settled:
    """Step in ticks until at rest (see the module docstring) or ``max_time`` s have passed.

    After ``quench_after`` s without rest, every live grain's motion is damped with the time
    constant ``solver`` quench_tau until the loop ends (:meth:`.cpu.Simulation.set_damping`):
    frictionless grains slide on flat floors and rattle in their cages with nothing but
    contact damping to stop them, so their speeds may never all fall below the settle speed.
    Damping makes no force at rest, so it does not move the state a pack rests in.

    Args:
        sim: the simulation.
        min_time: shortest time, simulated s.
        max_time: the loop gives up after this many simulated s.
        label: the phase, for the progress bar.
        progress: optional progress bar.
        on_tick: callable(sim) run before each tick (shaking, lid control...).
        after_tick: callable(sim) run after each tick, before the rest test.
        still: extra rest condition, checked with the speeds at each tick end.
        quench_after: simulated s before the motion is damped (inf: never).

    Returns:
        Whether it came to rest, the time spent, the last fastest speed, when damping began.
    """
    try:
        return _settle_loop(sim, min_time, max_time, label, progress, on_tick, after_tick, still, quench_after)
    finally:
        sim.set_damping(None)


class RestTest:
    """The settle rule, checked at tick ends (see the module docstring): at rest once
    :data:`SETTLE_CHECKS` tick ends in a row had a rest speed below the settle speed.

    Args:
        window: simulated s of the mean speed (one tick; widened once a phase is damped).
    """

    def __init__(self, window: float):
        self.window = MeanSpeedWindow(window)
        self.calm = 0

    def update(self, sim: Simulation, still: Callable[[], bool] | None = None) -> tuple[bool, float, float, float]:
        """Check the live grains after a tick (``still``: an extra condition for a calm tick).

        Returns:
            at rest, the fastest grain's speed, the fastest mean speed and the rest speed, m/s.
        """
        live = sim.live()
        vmax = float(sim.speeds(live).max()) if len(live) else 0.0
        vmean = self.window.update(live, sim.qpos(live)[:, :3], sim.data.time)
        speed = float(rest_speed(vmax, vmean))
        self.calm = self.calm + 1 if speed < sim.opts.settle_speed and (still is None or still()) else 0
        return self.calm >= SETTLE_CHECKS, vmax, vmean, speed


def _settle_loop(sim, min_time, max_time, label, progress, on_tick, after_tick, still, quench_after) -> Settled:
    nstep = tick_steps(sim.opts)
    t0 = sim.data.time
    quenched = None
    test = RestTest(nstep * sim.opts.timestep)  # one tick, until the quench
    while True:
        if quenched is None and sim.data.time - t0 >= quench_after:
            quenched = sim.data.time - t0
            sim.set_damping(sim.opts.quench_tau)
            test.window.window = QUENCHED_WINDOW_SECONDS
        if on_tick is not None:
            on_tick(sim)
        sim.step(nstep)
        if after_tick is not None:
            after_tick(sim)
        calm, vmax, vmean, speed = test.update(sim, still)
        elapsed = sim.data.time - t0
        if progress is not None:
            progress.settling(label, speed, sim.opts.settle_speed, sim.data.time)
        if calm and elapsed >= min_time:
            return Settled(True, elapsed, vmax, vmean, quenched)
        if elapsed > max_time:
            return Settled(False, elapsed, vmax, vmean, quenched)


class ViolentRattleWarning(UserWarning):
    """A phase rested by its grains' mean speed while its fastest grain rattled in place."""


def warn_if_violent_rattle(label: str, mean_speed: float, max_speed: float, settle_speed: float,
                           stacklevel: int = 2) -> bool:
    """Warn when a phase rested by its grains' mean speed while its fastest grain moved faster
    than :data:`VIOLENT_RATTLE` settle speeds (all m/s); returns whether it warned."""
    if max_speed <= VIOLENT_RATTLE * settle_speed:
        return False
    warnings.warn(f"{label}: at rest by the grains' mean speed ({mean_speed:.3g} m/s) while the fastest grain "
                  f"moves at {max_speed:.3g} m/s in place ({max_speed / settle_speed:.0f}x the settle speed "
                  f"{settle_speed:.3g} m/s): a contact the solver does not resolve; check the pack's deepest "
                  f"contact, or use preset 'accurate' / a smaller solver.timestep", ViolentRattleWarning,
                  stacklevel=stacklevel)
    return True


def run_until_rest(sim: Simulation, min_time: float, max_time: float, label: str,
                   progress: Progress | None = None, on_tick=None, after_tick=None) -> dict:
    """:func:`settle` (quenched after ``solver.quench_after`` s), and a layer that does not
    come to rest is an error.

    Returns:
        diagnostics: simulated time, final max speed and mean speed (m/s, :class:`Settled`),
        kinetic energy, and when the motion was damped (``quenched_after``, s; None: never).

    Raises:
        LayerNotSettled: after ``max_time`` simulated seconds.
    """
    out = settle(sim, min_time, max_time, label, progress, on_tick, after_tick, quench_after=sim.opts.quench_after)
    if not out.at_rest:
        damped = f", damped from {out.quenched_after:.2f} s" if out.quenched_after is not None else ""
        raise LayerNotSettled(
            f"{label}: not at rest after {out.time:.2f} s simulated (fastest grain {out.max_speed:.3g} m/s, fastest "
            f"mean speed {out.mean_speed:.3g} m/s, settle speed {sim.opts.settle_speed:.3g} m/s"
            f"{damped}): raise solver.max_layer_time, or use preset 'accurate' / a smaller solver.timestep if grains "
            f"keep jittering")
    warn_if_violent_rattle(label, out.mean_speed, out.max_speed, sim.opts.settle_speed, stacklevel=3)
    return {"time": out.time, "max_speed": out.max_speed, "mean_speed": out.mean_speed,
            "kinetic_energy": sim.kinetic_energy(), "quenched_after": out.quenched_after}


__all__ = ["TICK_SECONDS", "SETTLE_CHECKS", "QUENCHED_WINDOW_SECONDS", "VIOLENT_RATTLE", "ViolentRattleWarning", "warn_if_violent_rattle",
           "Progress", "set_sleep",
           "tick_steps", "report", "Settled", "RestTest", "settle", "run_until_rest"]
