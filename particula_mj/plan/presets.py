"""Solver presets and the resolution of a spec's SolverSettings into concrete MuJoCo options.

A preset fixes the *relative* choices (timestep as a fraction of the free-fall time over the
smallest grain, contact stiffness as a multiple of the timestep, iterations, sleeping); the
absolute values follow from the grains, so the same preset is equally safe for sand and for
gravel. What each preset costs and buys, and why its values, is in docs/presets.md (measured by
benchmarks/accuracy_cost.py; results in benchmarks/RESULTS.md). Every preset uses elliptic
friction cones: MuJoCo regularises each pyramidal cone edge with 2 mu^2 times the normal's R,
which makes low-friction contacts far harder than asked and CG unable to converge in a pile.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..spec import SolverSettings


@dataclass(frozen=True)
class Preset:
    """Relative solver choices.

    Attributes:
        dt_fraction: timestep = dt_fraction x sqrt(d_min / g), s.
        solver, iterations, tolerance, cone: MuJoCo solver options.
        solref_steps: contact time constant in timesteps (MuJoCo wants >= 2).
        solimp_width: impedance transition width as a fraction of d_min.
        sleep: island sleeping on.
        sleep_fraction: sleep tolerance as a fraction of sqrt(g d_min).
        settle_fraction: settle speed as a fraction of sqrt(g d_min).
        impedance: solimp (dmin, dmax): constraint impedance at zero and at ``solimp_width``
            penetration (closer to 1: harder contacts, less penetration, harder to solve).
        impratio: friction-to-normal impedance ratio (MuJoCo ``opt.impratio``, elliptic cones).
    """

    dt_fraction: float
    solver: str
    iterations: int
    tolerance: float
    cone: str
    solref_steps: float
    solimp_width: float
    sleep: bool
    sleep_fraction: float
    settle_fraction: float
    impedance: tuple[float, float] = (0.9, 0.95)
    impratio: float = 1.0


PRESETS: dict[str, Preset] = {
    "fast": Preset(0.125, "CG", 50, 1e-6, "elliptic", 2.0, 0.02, True, 0.05, 0.03, (0.9, 0.95)),
    "balanced": Preset(0.03125, "CG", 50, 1e-8, "elliptic", 2.5, 0.01, True, 0.03, 0.02, (0.95, 0.99)),
    "accurate": Preset(0.02, "CG", 100, 1e-10, "elliptic", 3.0, 0.005, True, 0.015, 0.01, (0.95, 0.99)),
}


@dataclass(frozen=True)
class SolverOptions:
    """Concrete options for one run (SI units).

    Attributes:
        timestep: s.
        solver: 'Newton', 'CG' or 'PGS'.
        iterations: solver iterations.
        tolerance: solver tolerance.
        cone: 'pyramidal' or 'elliptic'.
        solref_timeconst: contact time constant, s.
        solimp: (dmin, dmax, width[m]).
        impratio: friction-to-normal impedance ratio (MuJoCo ``opt.impratio``).
        sleep: island sleeping on.
        sleep_tolerance: MuJoCo sleep tolerance (velocity scale, m/s).
        settle_speed: m/s, a layer is at rest when every grain is slower, or no grain's mean
            speed over the rest rule's interval is (:mod:`..sim.rest`).
        max_layer_time: simulated s per layer before the run fails.
        deposition_rate: grains per simulated s, or None (as fast as space allows).
        drop_height: release height above the pile, in mean diameters.
        freeze_depth: burial freezing depth, mean diameters (0: off).
        freeze_interval: simulated s between burial checks.
        threads: MuJoCo worker threads (1: none).
        quench_after: simulated s of a rest phase before the grains' motion is damped (inf: never).
        quench_tau: time constant of that damping, s.
    """

    timestep: float
    solver: str
    iterations: int
    tolerance: float
    cone: str
    solref_timeconst: float
    solimp: tuple[float, float, float]
    sleep: bool
    sleep_tolerance: float
    settle_speed: float
    max_layer_time: float
    deposition_rate: float | None
    drop_height: float
    freeze_depth: float = 0.0
    freeze_interval: float = 0.1
    threads: int = 1
    quench_after: float = math.inf
    quench_tau: float = 0.0
    impratio: float = 1.0

    def to_dict(self) -> dict:
        from dataclasses import asdict

        return asdict(self)


QUENCH_TAU = 2.0
"""Damping time constant of a quenched rest phase, in free-fall times sqrt(d_min / g): a
grain falling under it reaches at most QUENCH_TAU sqrt(g d_min) (0.63 m/s for 1 cm grains),
and a sliding one stops within a few time constants."""

LOAD_DEPTH = 20.0
"""Pile depth, in smallest diameters, whose weight the presets' relative timesteps are tuned
for. A resting contact's penetration grows as its load x (contact time constant)^2, so a lid
pressing with more than that weight shortens the timestep (see :func:`load_factor`)."""


def load_factor(pressure: float, density: float, d_min: float, gravity: float = 9.81) -> float:
    """Load on the grains relative to the weight of LOAD_DEPTH layers of the smallest grains:
    ``1 + pressure / (density g d_min LOAD_DEPTH)`` (1 without a lid).

    Args:
        pressure: lid pressure (or, in height mode, its force cap over its area), Pa.
        density: lightest grain density, kg/m^3.
        d_min: smallest grain diameter, m.
        gravity: m/s^2.
    """
    return 1.0 + max(pressure, 0.0) / (density * gravity * d_min * LOAD_DEPTH)


def resolve_solver(settings: SolverSettings, d_min: float, gravity: float = 9.81, pressure: float = 0.0,
                   density: float = 2650.0) -> SolverOptions:
    """Fill every None in ``settings`` from its preset and the smallest grain.

    The timestep is ``dt_fraction x sqrt(d_min / g) / sqrt(load_factor)``: under a lid whose
    pressure outweighs LOAD_DEPTH grain layers, the contact time constant (a number of
    timesteps) shrinks with the square root of the load, which keeps the penetration under the
    lid at the level the preset gives under gravity (1e5 Pa on 1 cm quartz grains: 20 x the
    load, 4.5 x smaller timestep; 17 % of d_min penetration without this, 0.7 % with it).

    Args:
        settings: the spec's solver settings.
        d_min: smallest grain diameter in the pack, m.
        gravity: m/s^2.
        pressure: largest lid pressure the pack will feel, Pa (0: no lid).
        density: lightest grain density, kg/m^3 (with ``pressure``).

    Returns:
        SolverOptions with the contact time constant kept >= 2 x timestep.
    """
    p = PRESETS[settings.preset]
    t_free = math.sqrt(d_min / gravity)
    v_scale = math.sqrt(gravity * d_min)
    load = load_factor(pressure, density, d_min, gravity)
    dt = settings.timestep if settings.timestep is not None else p.dt_fraction * t_free / math.sqrt(load)
    solref = settings.solref_timeconst if settings.solref_timeconst is not None else p.solref_steps * dt
    solref = max(solref, 2.0 * dt)
    solimp = settings.solimp if settings.solimp is not None else (*p.impedance, p.solimp_width * d_min)
    return SolverOptions(
        timestep=dt,
        solver=settings.solver or p.solver,
        iterations=settings.iterations or p.iterations,
        tolerance=settings.tolerance or p.tolerance,
        cone=settings.cone or p.cone,
        solref_timeconst=solref,
        solimp=tuple(float(x) for x in solimp),
        sleep=p.sleep if settings.sleep is None else settings.sleep,
        sleep_tolerance=settings.sleep_tolerance or p.sleep_fraction * v_scale,
        settle_speed=settings.settle_speed or p.settle_fraction * v_scale,
        max_layer_time=settings.max_layer_time,
        deposition_rate=settings.deposition_rate,
        drop_height=settings.drop_height,
        freeze_depth=settings.freeze_depth,
        freeze_interval=settings.freeze_interval,
        threads=settings.threads if settings.threads is not None else available_cores(),
        quench_after=float(settings.quench_after),
        quench_tau=QUENCH_TAU * t_free,
        impratio=float(settings.impratio or p.impratio),
    )


def available_cores() -> int:
    """CPU cores this process may run on (its affinity mask where the OS has one)."""
    import os

    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # macOS, Windows
        return os.cpu_count() or 1


def damping_ratio(restitution: float) -> float:
    """Contact damping ratio giving a coefficient of restitution ``e`` for a linear
    spring-damper contact: zeta = -ln e / sqrt(pi^2 + ln^2 e) (e = 0 -> 1, critical)."""
    if restitution <= 0:
        return 1.0
    ln_e = math.log(restitution)
    return -ln_e / math.sqrt(math.pi ** 2 + ln_e ** 2)
