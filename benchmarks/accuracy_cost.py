"""What accuracy costs in time (issue 6): wall time against the error of what users measure.

For a fixed set of small scenes (monodisperse spheres, Perlin grains of amplitude 0.2 and 0.5,
log-normal polydisperse spheres; friction 0.5, restitution 0.1, a 1:1:1.5 auto-sized box), one
knob of the 'balanced' preset is changed at a time (timestep, solver, iterations, friction
cone, hull vertex cap, contact softness, settle speed, sleeping), plus the three presets. Each
run is a loose pour of ``--n`` grains with seed 0; its outputs are compared with a converged
reference run of the same scene and seed (the 'accurate' settings pushed further: a quarter of
the balanced timestep, many iterations, stiffer contacts, a finer hull, a lower settle speed).

Errors (per scene, then averaged over the scenes):

* ``d_phi``: |interior porosity - reference's| (interior: ``--wall-band`` mean diameters away
  from walls, floor and top surface; exact clipping of the grains' meshes);
* ``d_Z``: |mean coordination number of interior grains - reference's| (MuJoCo contacts,
  grains at least one mean diameter from walls and top);
* ``pen``: deepest interpenetration / smallest diameter (the rigid-grain truth is 0);
* ``ke``: residual kinetic energy at the end / (total weight x mean diameter) (truth: 0).

Granular pours are chaotic: the same seed gives the same initial conditions, but any change of
a setting gives another realization of the pack. The reference is therefore also run with
``--ref-seeds`` seeds; the standard deviation of its porosity and coordination over those seeds
(``sd_phi``, ``sd_Z``) is printed next to each error. An error within ~1.4 x that spread
(the spread of a difference of two realizations) is indistinguishable from noise.

**Presets ranked on statistics** (``--part presets``, issue 16): each preset runs over
``--seeds`` seeds too, and its error is the difference of its mean from the reference's mean
with a 95 % confidence interval (Welch's t); a preset whose interval contains 0 has an error
not distinguishable from zero at that number of seeds (the table marks it ``~0``).

**The frontier** (``--part frontier``): 'balanced' with its timestep 1.4-2.8 times longer (the
contact time constant a fixed number of those timesteps, so the overlap grows with the
timestep squared), beside 'fast', 'balanced' and the reference, each over ``--seeds`` seeds in
one run, so that the cost ratios are measured side by side; the report fits the porosity
error against the factor squared and says where it reaches 0.005.

Cost is the CPU time of the process building the pack (``time.process_time``; MuJoCo steps
on one thread), which a shared machine's load inflates far less than wall time; wall time is
recorded too. Runs are cached in the JSON file (``--json``), keyed by scene, variant and seed, so parts can
run in separate processes (e.g. the reference on one core, the variants on the other) and the
report can be rebuilt without rerunning::

    python benchmarks/accuracy_cost.py --part reference &     # 5 seeds a scene
    python benchmarks/accuracy_cost.py --part presets         # the presets over 5 seeds a scene
    python benchmarks/accuracy_cost.py --part variants        # the one-knob sweep (seed 0)
    python benchmarks/accuracy_cost.py --part report          # table, JSON, benchmarks/accuracy_cost.png
    python benchmarks/accuracy_cost.py --part frontier --n 500 --scenes spheres perlin0.2 --seeds 6 --max-time 5 \
        --json benchmarks/issue16/accuracy_frontier_500.json [--reverse]   # 'balanced', longer timesteps

``--part all`` runs everything in one process. A run that fails (diverges, or does not come to
rest within ``--max-time`` simulated seconds) is recorded with its wall time and reason.
"""

from __future__ import annotations

import argparse
import json
import math
import time
import traceback
from dataclasses import replace
from pathlib import Path

import numpy as np

from particula_mj import spec as S
from particula_mj.plan.population import plan_population
from particula_mj.plan.presets import PRESETS, Preset

HERE = Path(__file__).resolve().parent
SCENES = ("spheres", "perlin0.2", "perlin0.5", "polydisperse")
DIAMETER = 0.01
"""Mean grain diameter, m."""


def scene_spec(scene: str, n: int, seed: int, hull: int = 32, max_time: float = 10.0) -> S.PackSpec:
    """The loose-pour spec of one scene (solver settings: 'balanced' defaults)."""
    size = S.SizeDistribution(kind="constant", diameter=DIAMETER)
    if scene == "spheres":
        shape = S.GrainShape(kind="sphere")
    elif scene.startswith("perlin"):
        shape = S.GrainShape(kind="perlin", amplitude=float(scene[6:]), frequency=1.0, unique_shapes=16,
                             max_hull_vertices=hull)
    elif scene == "polydisperse":
        shape = S.GrainShape(kind="sphere")
        size = S.SizeDistribution(kind="lognormal", mean=DIAMETER, std=0.3 * DIAMETER,
                                  min_diameter=0.5 * DIAMETER, max_diameter=2.0 * DIAMETER)
    else:
        raise ValueError(f"scene = {scene!r}: must be one of {SCENES}")
    group = S.GrainGroup(shape=shape, size=size, friction=0.5, restitution=0.1)
    return S.PackSpec(name=scene, grain_count=n, seed=seed, layers=(S.Layer(groups=(group,), rest_time=0.2),),
                      container=S.Container(kind="box", size=(1.0, 1.0, 1.5)),
                      solver=S.SolverSettings(max_layer_time=max_time))


# -- knobs -------------------------------------------------------------------------------------
# Each variant maps (spec, d_min) -> spec. Relative knobs are expressed in the units of the
# presets (fractions of sqrt(d_min / g), timesteps, fractions of d_min) and turned into the
# absolute SolverSettings fields here.

def _solver(spec: S.PackSpec, **kw) -> S.PackSpec:
    return replace(spec, solver=replace(spec.solver, **kw))


def _hull(spec: S.PackSpec, cap: int) -> S.PackSpec:
    layers = tuple(replace(l, groups=tuple(replace(g, shape=replace(g.shape, max_hull_vertices=cap))
                                           for g in l.groups)) for l in spec.layers)
    return replace(spec, layers=layers)


SWEEP_BASE = Preset(dt_fraction=0.0625, solver="CG", iterations=50, tolerance=1e-8, cone="elliptic",
                    solref_steps=2.5, solimp_width=0.01, sleep=True, sleep_fraction=0.03, settle_fraction=0.02,
                    impedance=(0.95, 0.99))
"""The settings every knob is varied from: the 'balanced' preset as it stood when the sweep was
run (the sweep led to the current table: its 'timestep x0.5' point is today's 'balanced').
Fixed here so that cached runs stay valid when the PRESETS table changes."""


def _base() -> Preset:
    return SWEEP_BASE


def _sweep(spec: S.PackSpec, d_min: float, g: float = 9.81) -> S.PackSpec:
    """``spec`` with every solver setting given explicitly from SWEEP_BASE."""
    b = SWEEP_BASE
    dt = b.dt_fraction * _t(d_min, g)
    return _solver(spec, timestep=dt, solver=b.solver, iterations=b.iterations, tolerance=b.tolerance, cone=b.cone,
                   solref_timeconst=b.solref_steps * dt, solimp=(*b.impedance, b.solimp_width * d_min), sleep=b.sleep,
                   sleep_tolerance=b.sleep_fraction * _v(d_min, g), settle_speed=b.settle_fraction * _v(d_min, g))


def _t(d_min: float, g: float = 9.81) -> float:
    return math.sqrt(d_min / g)


def _v(d_min: float, g: float = 9.81) -> float:
    return math.sqrt(g * d_min)


def _dt_variant(factor: float, base: Preset = SWEEP_BASE, solref_steps: float | None = None):
    """``base``'s timestep ``factor`` times longer, with a contact time constant of
    ``solref_steps`` of those timesteps (None: ``base``'s number)."""
    def f(spec, d_min):
        dt = factor * base.dt_fraction * _t(d_min)
        return _solver(spec, timestep=dt, solref_timeconst=(solref_steps or base.solref_steps) * dt)
    return f


def _solref_variant(steps: float):
    def f(spec, d_min):
        b = _base()
        dt = b.dt_fraction * _t(d_min)
        return _solver(spec, timestep=dt, solref_timeconst=steps * dt)
    return f


def _solimp_variant(impedance=None, width=None):
    def f(spec, d_min):
        b = _base()
        imp = impedance or b.impedance
        w = (width if width is not None else b.solimp_width) * d_min
        return _solver(spec, solimp=(imp[0], imp[1], w))
    return f


def _settle_variant(factor: float):
    def f(spec, d_min):
        return _solver(spec, settle_speed=factor * _base().settle_fraction * _v(d_min))
    return f


REF_DT_FRACTION = 0.015
"""Reference timestep / sqrt(d_min / g) (balanced: 0.0625, accurate: 0.03)."""


def reference(spec: S.PackSpec, d_min: float) -> S.PackSpec:
    """The converged reference: accurate settings pushed further (absolute, independent of
    the presets' current values): timestep 0.015 sqrt(d_min / g), CG with 200 iterations,
    elliptic cones, contact time constant 4 timesteps, impedance 0.95-0.99 over 0.5 % of
    d_min, hull cap 64, settle speed 0.005 sqrt(g d_min)."""
    dt = REF_DT_FRACTION * _t(d_min)
    spec = _hull(spec, 64)
    return _solver(spec, preset="accurate", timestep=dt, solver="CG", iterations=200, tolerance=1e-12,
                   cone="elliptic", solref_timeconst=4 * dt, solimp=(0.95, 0.99, 0.005 * d_min), sleep=True,
                   sleep_tolerance=0.01 * _v(d_min), settle_speed=0.005 * _v(d_min),
                   max_layer_time=4 * spec.solver.max_layer_time)


KNOBS = {
    "timestep x2": _dt_variant(2.0),
    "timestep x0.5": _dt_variant(0.5),
    "solver PGS": lambda s, d: _solver(s, solver="PGS"),
    "iterations 20": lambda s, d: _solver(s, iterations=20),
    "iterations 100": lambda s, d: _solver(s, iterations=100),
    "cone pyramidal": lambda s, d: _solver(s, cone="pyramidal"),
    "pyramidal 0.9-0.95": lambda s, d: _solimp_variant(impedance=(0.9, 0.95))(_solver(s, cone="pyramidal"), d),
    "hull cap 16": lambda s, d: _hull(s, 16),
    "hull cap 64": lambda s, d: _hull(s, 64),
    "solref 2 steps": _solref_variant(2.0),
    "solref 5 steps": _solref_variant(5.0),
    "solimp 0.9-0.95": _solimp_variant(impedance=(0.9, 0.95)),
    "solimp width x5": _solimp_variant(width=5 * SWEEP_BASE.solimp_width),
    "settle speed x3": _settle_variant(3.0),
    "settle speed x0.3": _settle_variant(0.3),
    "sleep off": lambda s, d: _solver(s, sleep=False),
    "solver Newton": lambda s, d: _solver(s, solver="Newton"),
}
"""One change each, applied on top of SWEEP_BASE."""

VARIANTS = {
    "preset fast": lambda s, d: _solver(s, preset="fast"),
    "preset balanced": lambda s, d: s,
    "preset accurate": lambda s, d: _solver(s, preset="accurate"),
    "sweep base": _sweep,
    **{name: (lambda knob: lambda s, d: knob(_sweep(s, d), d))(knob) for name, knob in KNOBS.items()},
}
PRESET_VARIANTS = ("preset fast", "preset balanced", "preset accurate")
"""Variants run over ``--seeds`` seeds and ranked on statistics (:func:`ranked`)."""


FRONTIER = {
    "balanced dt x1.4": (1.4, None),
    "balanced dt x2": (2.0, None),
    "balanced dt x2 solref 2": (2.0, 2.0),
    "balanced dt x2.8": (2.8, None),
}
"""The cost-error frontier (``--part frontier``): today's 'balanced' with a longer timestep
(and so a longer contact time constant, the overlap's scale), each over ``--seeds`` seeds
beside the presets. {name: (timestep factor, contact time constant in timesteps or None:
balanced's)}; the variant is ``_dt_variant(factor, PRESETS['balanced'], steps)``. (At 4x,
'fast''s timestep, 1000 Perlin grains of amplitude 0.2 did not come to rest in 10 s
simulated: fastest grain 0.49 m/s.)"""

SHAPE_ONLY = ("hull cap 16", "hull cap 64")
"""Variants that only matter for mesh grains (skipped for sphere scenes)."""


def applies(variant: str, scene: str) -> bool:
    if variant in SHAPE_ONLY and not scene.startswith("perlin"):
        return False
    return True


# -- one run -----------------------------------------------------------------------------------

def measure(spec: S.PackSpec, wall_band: float, extra=None) -> dict:
    """Build ``spec`` and return its wall time and outputs (or the failure), with
    ``extra(pack)`` (a dict) merged in when given."""
    from particula_mj.analysis.contacts import coordination
    from particula_mj.analysis.porosity import container_region, interior_region, mesh_porosity, top_surface
    from particula_mj.sim.protocol import build_pack

    t, c = time.perf_counter(), time.process_time()
    try:
        pack = build_pack(spec)
    except Exception as exc:  # noqa: BLE001 - a failed setting is a result
        return {"ok": False, "wall_s": time.perf_counter() - t, "cpu_s": time.process_time() - c,
                "error": f"{type(exc).__name__}: {str(exc).splitlines()[0][:200]}"}
    wall, cpu = time.perf_counter() - t, time.process_time() - c
    prov = pack.provenance
    top = top_surface(pack)
    d_mean = float(np.mean(pack.equivalent_diameter))
    weight = float(pack.mass.sum()) * spec.gravity
    last = [l for l in prov["layers"] if "kinetic_energy" in l][-1]
    try:
        phi_int = mesh_porosity(pack, interior_region(pack, wall_band, top)).porosity
    except ValueError:
        phi_int = math.nan
    return {
        "ok": True, "wall_s": wall, "cpu_s": cpu, "mj_step_s": prov["wall_time"]["mj_step"], "steps": prov["steps"],
        "sim_s": prov["simulated_time"], "timestep": prov["solver"]["timestep"],
        "porosity_interior": float(phi_int),
        "porosity_bulk": float(mesh_porosity(pack, container_region(pack, top)).porosity),
        "coordination": float(coordination(pack, exclude_band=1.0, top=top)["mean"]),
        "pen_over_dmin": float(prov["max_penetration"] / pack.scale.min()),
        "ke": float(last["kinetic_energy"] / (weight * d_mean)),
        "max_speed": float(last["max_speed"]), "settle_speed": prov["solver"]["settle_speed"],
        "unsupported": int(prov["unsupported_grains"]), "warnings": prov["mujoco_warnings"],
        "solver": {k: v for k, v in prov["solver"].items()},
        **(extra(pack) if extra is not None else {}),
    }


# -- cache -------------------------------------------------------------------------------------

def load_cache(path: Path) -> dict:
    if path.is_file():
        return json.loads(path.read_text()).get("runs", {})
    return {}


def save_cache(path: Path, runs: dict, meta: dict) -> None:
    """Merge ``runs`` into the JSON file (under a lock: parts may run in parallel)."""
    import fcntl
    import tempfile

    with open(Path(tempfile.gettempdir()) / f"{path.name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        data = json.loads(path.read_text()) if path.is_file() else {}
        data["runs"] = {**data.get("runs", {}), **runs}
        data.setdefault("meta", {}).update(meta)
        path.write_text(json.dumps(data, indent=1, default=float))


def key(scene: str, variant: str, seed: int, n: int) -> str:
    return f"{scene}|{variant}|{seed}|{n}"


def run_part(part: str, args, path: Path) -> None:
    todo = []
    if part in ("reference", "all"):
        todo += [(s, "reference", seed) for seed in range(args.ref_seeds) for s in args.scenes]
    if part in ("variants", "all"):
        todo += [(s, v, 0) for v in args.variants for s in args.scenes if applies(v, s)]
    if part in ("presets", "all"):
        todo += [(s, v, seed) for seed in range(args.seeds) for v in PRESET_VARIANTS for s in args.scenes]
    if part == "frontier":
        todo += [(s, v, seed) for seed in range(args.seeds) for v in ("reference", "preset balanced", "preset fast",
                                                                      *FRONTIER) for s in args.scenes]
        if args.reverse:     # a second process working from the other end (the cache skips what is done)
            todo.reverse()
    for scene, variant, seed in todo:
        k = key(scene, variant, seed, args.n)
        if k in load_cache(path) and not args.force:
            continue
        spec = scene_spec(scene, args.n, seed, max_time=args.max_time)
        d_min = float(plan_population(spec).diameter.min())
        if variant == "reference":
            spec = reference(spec, d_min)
        elif variant in FRONTIER:
            factor, steps = FRONTIER[variant]
            spec = _dt_variant(factor, PRESETS["balanced"], steps)(spec, d_min)
        else:
            spec = VARIANTS[variant](spec, d_min)
        try:
            row = measure(spec, args.wall_band)
        except Exception:  # analysis failure: record, continue
            row = {"ok": False, "wall_s": math.nan, "error": traceback.format_exc(limit=2)[-300:]}
        row.update({"scene": scene, "variant": variant, "seed": seed, "n": args.n})
        save_cache(path, {k: row}, {"n": args.n, "wall_band": args.wall_band})
        status = (f"phi {row['porosity_interior']:.4f} Z {row['coordination']:.2f} pen {row['pen_over_dmin']:.4f}"
                  if row["ok"] else row["error"][:100])
        print(f"{scene:13} {variant:18} seed {seed}: {row['wall_s']:7.1f} s wall {row.get('cpu_s', math.nan):7.1f} s CPU"
              f"  {status}", flush=True)


# -- report ------------------------------------------------------------------------------------

def summarize(runs: dict, n: int, scenes, variants) -> tuple[list[dict], dict]:
    """Per-variant errors averaged over scenes, and the reference spread."""
    ref = {s: [runs[k] for k in runs if k.startswith(f"{s}|reference|") and k.endswith(f"|{n}") and runs[k]["ok"]]
           for s in scenes}
    spread = {}
    for s in scenes:
        rows = ref[s]
        spread[s] = {
            "phi_seed0": next((r["porosity_interior"] for r in rows if r["seed"] == 0), math.nan),
            "Z_seed0": next((r["coordination"] for r in rows if r["seed"] == 0), math.nan),
            "sd_phi": float(np.std([r["porosity_interior"] for r in rows], ddof=1)) if len(rows) > 1 else math.nan,
            "sd_Z": float(np.std([r["coordination"] for r in rows], ddof=1)) if len(rows) > 1 else math.nan,
            "pen": float(np.mean([r["pen_over_dmin"] for r in rows])) if rows else math.nan,
            "wall_s": float(np.mean([r["wall_s"] for r in rows])) if rows else math.nan,
            "seeds": len(rows),
        }
    table = []
    for v in ["reference"] + list(variants):
        per = {}
        for s in scenes:
            if v != "reference" and not applies(v, s):
                r = runs.get(key(s, "sweep base", 0, n))  # the knob changes nothing in this scene
            else:
                r = runs.get(key(s, v, 0, n))
            if r is None:
                continue
            per[s] = r
        if not per:
            continue
        ok = all(r["ok"] for r in per.values()) and len(per) == len(scenes)
        row = {"variant": v, "ok": ok, "wall_s": float(sum(r["wall_s"] for r in per.values())),
               "cpu_s": float(sum(r.get("cpu_s", math.nan) for r in per.values())),
               "failed": [s for s, r in per.items() if not r["ok"]],
               "errors": {s: r.get("error") for s, r in per.items() if not r["ok"]}}
        good = {s: r for s, r in per.items() if r["ok"]}
        if good:
            row["d_phi"] = float(np.nanmean([abs(r["porosity_interior"] - spread[s]["phi_seed0"]) for s, r in good.items()]))
            row["d_Z"] = float(np.nanmean([abs(r["coordination"] - spread[s]["Z_seed0"]) for s, r in good.items()]))
            row["pen"] = float(np.mean([r["pen_over_dmin"] for r in good.values()]))
            row["pen_max"] = float(np.max([r["pen_over_dmin"] for r in good.values()]))
            row["ke"] = float(np.mean([r["ke"] for r in good.values()]))
            row["per_scene"] = {s: {k: r.get(k) for k in ("wall_s", "cpu_s", "porosity_interior", "porosity_bulk", "coordination",
                                                      "pen_over_dmin", "ke", "sim_s", "steps")} for s, r in good.items()}
        table.append(row)
    return table, spread


def ranked(runs: dict, n: int, scenes, variants=PRESET_VARIANTS) -> dict:
    """Each variant's interior-porosity and coordination error against the reference, on
    statistics: per scene, the difference of the means over seeds (variant - reference) with
    its 95 % confidence interval (Welch's t, unequal variances), and whether it is
    distinguishable from zero (the interval excludes 0); the cost is the median CPU s per run.

    Returns:
        {variant: {scene: {...}}} and, per variant, 'worst': the largest |difference| and the
        largest interval bound away from zero over the scenes.
    """
    from scipy.stats import ttest_ind

    def values(scene, variant, field):
        return np.array([r[field] for k, r in runs.items() if k.startswith(f"{scene}|{variant}|")
                         and k.endswith(f"|{n}") and r.get("ok") and math.isfinite(r.get(field, math.nan))])

    out = {}
    for v in variants:
        per = {}
        for s in scenes:
            row = {}
            for field, name in (("porosity_interior", "phi"), ("coordination", "Z")):
                x, ref = values(s, v, field), values(s, "reference", field)
                if len(x) < 2 or len(ref) < 2:
                    continue
                ci = ttest_ind(x, ref, equal_var=False).confidence_interval(0.95)
                row[name] = {"diff": float(x.mean() - ref.mean()), "low": float(ci.low), "high": float(ci.high),
                             "zero_excluded": bool(ci.low > 0 or ci.high < 0), "seeds": len(x), "ref_seeds": len(ref),
                             "mean": float(x.mean()), "ref_mean": float(ref.mean()), "sd": float(x.std(ddof=1)),
                             "ref_sd": float(ref.std(ddof=1))}
            cpu = [r["cpu_s"] for k, r in runs.items() if k.startswith(f"{s}|{v}|") and k.endswith(f"|{n}")]
            row["cpu_s"] = float(np.median(cpu)) if cpu else math.nan
            row["failed"] = sum(1 for k, r in runs.items() if k.startswith(f"{s}|{v}|") and k.endswith(f"|{n}")
                                and not r.get("ok"))
            per[s] = row
        phis = [r["phi"] for r in per.values() if "phi" in r]
        per["worst"] = {"abs_diff": max((abs(p["diff"]) for p in phis), default=math.nan),
                        "bound": max((max(abs(p["low"]), abs(p["high"])) for p in phis), default=math.nan),
                        "cpu_s": float(sum(r["cpu_s"] for k, r in per.items() if k != "worst"))}
        out[v] = per
    return out


def print_ranked(rank: dict, scenes) -> None:
    base = rank.get("preset balanced", {}).get("worst", {}).get("cpu_s", math.nan)
    print("\npresets ranked on statistics: interior porosity, mean over seeds - reference mean, 95 % CI (Welch)")
    print(f"{'variant':24} {'CPU x bal':>9}  " + "  ".join(f"{s:>28}" for s in scenes) + "   worst |d| (bound)")
    for v, per in rank.items():
        cells = []
        for s in scenes:
            p = per.get(s, {}).get("phi")
            if p is None:
                cells.append(f"{'n/a':>28}")
                continue
            mark = "" if p["zero_excluded"] else " ~0"
            cells.append(f"{p['diff']:+.4f} [{p['low']:+.4f},{p['high']:+.4f}]{mark:3}".rjust(28))
        w = per["worst"]
        print(f"{v:24} {w['cpu_s'] / base:9.2f}  " + "  ".join(cells) + f"   {w['abs_diff']:.4f} ({w['bound']:.4f})")
    print("(~0: the interval contains 0 - the error is not distinguishable from zero at this number of seeds)")


def pareto(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the non-dominated points (lower time and lower error), sorted by time."""
    idx = [i for i, (t, e) in enumerate(points) if math.isfinite(t) and math.isfinite(e)]
    front = [i for i in idx if not any(points[j][0] <= points[i][0] and points[j][1] <= points[i][1]
                                       and points[j] != points[i] for j in idx)]
    return sorted(front, key=lambda i: points[i][0])


def report(path: Path, args) -> None:
    runs = load_cache(path)
    table, spread = summarize(runs, args.n, args.scenes, args.variants)
    sd_phi = float(np.nanmean([spread[s]["sd_phi"] for s in args.scenes]))
    sd_z = float(np.nanmean([spread[s]["sd_Z"] for s in args.scenes]))
    print(f"\nN = {args.n} grains per scene; scenes: {', '.join(args.scenes)}; interior band {args.wall_band} d")
    print("reference (seed 0) and its spread over seeds:")
    for s in args.scenes:
        sp = spread[s]
        print(f"  {s:13} phi {sp['phi_seed0']:.4f} (sd {sp['sd_phi']:.4f})  Z {sp['Z_seed0']:.2f} (sd {sp['sd_Z']:.2f})"
              f"  pen/d {sp['pen']:.4f}  wall {sp['wall_s']:.0f} s  seeds {sp['seeds']}")
    base = next((r for r in table if r["variant"] == "preset balanced"), None)
    print(f"\nerrors averaged over the scenes (sd_phi = {sd_phi:.4f}, sd_Z = {sd_z:.2f}: the reference's own "
          f"realization spread; |d| < 1.4 sd is noise)")
    head = (f"{'variant':18} {'CPU s':>7} {'x bal':>6} {'wall s':>7} {'d_phi':>7} {'d_Z':>6} {'pen/d':>7} {'max':>7} "
            f"{'KE':>9}  notes")
    print(head)
    print("-" * len(head))
    for r in table:
        rel = r["cpu_s"] / base["cpu_s"] if base else math.nan
        if "d_phi" in r:
            note = "" if r["ok"] else "FAILED: " + ", ".join(r["failed"])
            print(f"{r['variant']:18} {r['cpu_s']:7.1f} {rel:6.2f} {r['wall_s']:7.1f} {r['d_phi']:7.4f} {r['d_Z']:6.2f} "
                  f"{r['pen']:7.4f} "
                  f"{r['pen_max']:7.4f} {r['ke']:9.2e}  {note}")
        else:
            print(f"{r['variant']:18} {r['cpu_s']:7.1f} {rel:6.2f} {r['wall_s']:7.1f}  all failed: "
                  + "; ".join(f"{s}: {e[:60]}" for s, e in r["errors"].items()))
    rank = ranked(runs, args.n, args.scenes)
    print_ranked(rank, args.scenes)
    data = json.loads(path.read_text())
    data["summary"] = {"table": table, "spread": spread, "sd_phi": sd_phi, "sd_Z": sd_z, "n": args.n,
                       "scenes": list(args.scenes), "ranked": rank}
    path.write_text(json.dumps(data, indent=1, default=float))
    plot(table, sd_phi, sd_z, Path(args.plot))
    print(f"\nwrote {path} and {args.plot}")


def frontier_report(path: Path, args) -> None:
    """The frontier's table (:func:`ranked` over the presets and :data:`FRONTIER`, CPU x the
    same run's 'balanced') and, per scene, a least-squares line of the porosity error against
    the timestep factor squared (the overlap's scale at a fixed number of steps per contact
    time constant), with the factor at which that line reaches an error of 0.005."""
    runs = load_cache(path)
    names = ("preset balanced", "preset fast", *FRONTIER)
    rank = ranked(runs, args.n, args.scenes, names)
    print(f"\nN = {args.n} grains per scene, interior band {args.wall_band} d, {args.seeds} seeds a variant")
    print_ranked(rank, args.scenes)
    factor = {"preset balanced": 1.0, **{k: f for k, (f, steps) in FRONTIER.items() if steps is None}}
    fits = {}
    for s in args.scenes:
        pts = [(factor[v] ** 2, rank[v][s]["phi"]["diff"]) for v in factor if "phi" in rank[v].get(s, {})]
        if len(pts) < 3:
            continue
        x, y = np.array(pts).T
        slope, intercept = np.polyfit(x, y, 1)
        reach = math.sqrt(max(0.0, (math.copysign(0.005, slope) - intercept) / slope)) if slope else math.inf
        cost = {v: rank[v][s]["cpu_s"] / rank["preset balanced"][s]["cpu_s"] for v in factor if v in rank}
        fits[s] = {"slope_per_factor2": float(slope), "intercept": float(intercept), "factor_at_0.005": reach,
                   "cpu_x_balanced": cost}
        print(f"{s:13} error = {intercept:+.4f} {slope:+.4f} x factor^2; |error| 0.005 at factor {reach:.2f}; "
              "CPU x balanced: " + ", ".join(f"{factor[v]:g}: {c:.2f}" for v, c in cost.items()))
    data = json.loads(path.read_text())
    data["frontier"] = {"ranked": rank, "fits": fits, "n": args.n, "scenes": list(args.scenes), "seeds": args.seeds}
    path.write_text(json.dumps(data, indent=1, default=float))
    print(f"\nwrote {path}")


def plot(table: list[dict], sd_phi: float, sd_z: float, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [r for r in table if r["ok"] and r["variant"] != "reference" and math.isfinite(r["cpu_s"])]
    if not rows:
        return
    metrics = [("d_phi", "|interior porosity error|", sd_phi), ("d_Z", "|coordination error|", sd_z),
               ("pen", "deepest overlap / d_min (mean of scenes)", None),
               ("ke", "residual KE / (W d) (0 drawn at 1e-12)", None)]
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    for ax, (m, label, sd) in zip(axes.ravel(), metrics):
        pts = [(r["cpu_s"], r[m]) for r in rows]
        for r, (t, e) in zip(rows, pts):
            preset = r["variant"].startswith("preset")
            ax.scatter(t, max(e, 1e-12), marker="*" if preset else "o", s=120 if preset else 30,
                       color="C3" if preset else "C0", zorder=3)
            ax.annotate(r["variant"].replace("preset ", ""), (t, max(e, 1e-12)), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        front = pareto(pts)
        ax.plot([pts[i][0] for i in front], [max(pts[i][1], 1e-12) for i in front], "k--", lw=1,
                label="Pareto front", zorder=2)
        if sd is not None and math.isfinite(sd):
            ax.axhspan(0, 1.4 * sd, color="0.85", zorder=1, label="realization spread (1.4 sd)")
        ax.set_xscale("log")
        if m in ("pen", "ke"):
            ax.set_yscale("log")
        ax.set_xlabel("CPU time to build the packs, all scenes (s)")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    fig.suptitle("Accuracy against cost: one knob at a time from the sweep base (stars: the presets; "
                 "'timestep x0.5' is today's balanced)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=("all", "reference", "variants", "presets", "frontier", "report", "frontier-report"),
                    default="all")
    ap.add_argument("--n", type=int, default=300, help="grains per scene")
    ap.add_argument("--scenes", nargs="+", default=list(SCENES), choices=SCENES)
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS), metavar="VARIANT")
    ap.add_argument("--ref-seeds", type=int, default=5, help="reference realizations")
    ap.add_argument("--seeds", type=int, default=5, help="realizations of each preset (--part presets)")
    ap.add_argument("--wall-band", type=float, default=1.5, help="interior porosity band, mean diameters")
    ap.add_argument("--max-time", type=float, default=10.0, help="simulated s per layer before a run fails")
    ap.add_argument("--json", default=str(HERE / "accuracy_cost.json"))
    ap.add_argument("--plot", default=str(HERE / "accuracy_cost.png"))
    ap.add_argument("--force", action="store_true", help="rerun cached runs")
    ap.add_argument("--reverse", action="store_true", help="--part frontier: run its list from the end")
    args = ap.parse_args()
    path = Path(args.json)
    if args.part in ("report", "frontier-report") and not path.is_file():
        ap.error(f"--json {path}: no such file (run a part that measures first)")
    if args.part not in ("report", "frontier-report"):
        run_part(args.part, args, path)
    if args.part in ("all", "report", "variants", "presets"):
        report(path, args)
    if args.part in ("frontier", "frontier-report"):
        frontier_report(path, args)


if __name__ == "__main__":
    main()
