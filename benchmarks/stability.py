"""Hard cases at sizes beyond CI (issue 6, part 2): the cases of tests/test_stability.py with
--scale times the grains, measured rather than asserted.

For each case: wall and CPU seconds, grains, the deepest contact over the smallest diameter
(against the bound the test states), the fastest grain at the end over the settle speed
(< 1: at rest), grains outside the container (and above the lid), MuJoCo warnings, and
whether the run raised (diverged or never at rest). One process per case with --jobs.

    python benchmarks/stability.py --scale 4 --jobs 2 --json stability.jsonl
    python benchmarks/stability.py --report stability.jsonl
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from particula_mj import spec as S

D = 0.01


def _group(shape=None, d=D, **kw):
    return S.GrainGroup(shape=shape or S.GrainShape(), size=S.SizeDistribution(kind="constant", diameter=d), **kw)


def _layer(*groups, n, seed=1, **kw):
    return S.PackSpec(grain_count=n, seed=seed, layers=(S.Layer(groups=groups, rest_time=0.2),), **kw)


def case_specs(scale: float) -> dict[str, tuple[S.PackSpec, float]]:
    """name -> (spec, overlap bound / d_min), the test suite's cases with ``scale`` x grains
    (fixed boxes grow in width by sqrt(scale), so the piles keep their depth ratio)."""
    n = lambda k: max(2, int(round(k * scale)))  # noqa: E731
    w = float(np.sqrt(scale))
    perlin1 = S.GrainShape(kind="perlin", amplitude=1.0, unique_shapes=8)
    perlin05 = S.GrainShape(kind="perlin", amplitude=0.5, unique_shapes=8)
    cemented = (S.Layer(name="thin", proportion=50, groups=(_group(d=0.008),), cement=True, rest_time=0.2),
                S.Layer(name="heavy", proportion=80, groups=(_group(d=0.012, density=20000.0),), rest_time=0.2))
    cases = {
        "size ratio 10": (_layer(_group(d=0.02, name="big", proportion=0.2),
                                 _group(d=0.002, name="small", proportion=0.8), n=n(100),
                                 solver=S.SolverSettings(max_layer_time=60.0)), 0.03),
        "disks (aspect 0.2)": (_layer(_group(S.GrainShape(kind="ellipsoid", aspect_ratio=0.2)), n=n(80)), 0.03),
        "needles (aspect 5)": (_layer(_group(S.GrainShape(kind="ellipsoid", aspect_ratio=5.0)), n=n(80),
                                      container=S.Container(size=(0.08 * w, 0.08 * w, 0.15), auto_size=False)), 0.03),
        "Perlin amplitude 1.0": (_layer(_group(perlin1), n=n(60)), 0.03),
        "thin cemented under heavy": (S.PackSpec(grain_count=n(130), seed=1, layers=cemented,
                                                 container=S.Container(size=(0.06 * w, 0.06 * w, 0.12),
                                                                       auto_size=False)), 0.03),
        "strong shaking (0.05)": (_layer(_group(), n=n(80), protocol="dense",
                                         shaking=S.Shaking(amplitude=0.05, duration=1.0)), 0.03),
        "lid at 1e5 Pa": (_layer(_group(), n=n(50), protocol="compacted", shaking=S.Shaking(duration=0.5),
                                 lid=S.Lid(enabled=True, pressure=1e5)), 0.05),
        "drop from 50 d": (_layer(_group(), n=n(80), solver=S.SolverSettings(drop_height=50.0)), 0.03),
        "preset fast, spheres + Perlin 0.5": (_layer(_group(name="spheres"), _group(perlin05, name="perlin"), n=n(80),
                                                     solver=S.SolverSettings(preset="fast")), 0.07),
        "mu 0.1, column 3 d wide": (_layer(_group(friction=0.1), n=n(120), seed=0,
                                           container=S.Container(size=(0.03, 0.03, 0.3 * scale), auto_size=False)),
                                    0.03),
    }
    return cases


def _final_speed(prov: dict) -> float:
    last = prov["layers"][-1]
    for key, sub in (("press", None), ("protocol_shake", "settle"), ("shake", "settle")):
        if key in last:
            return last[key]["max_grain_speed"] if key == "press" else last[key][sub]["max_speed"]
    return last["max_speed"]


def run_case(name: str, scale: float) -> dict:
    from particula_mj.container import inside_container
    from particula_mj.sim.protocol import build_pack

    spec, bound = case_specs(scale)[name]
    t, c = time.perf_counter(), time.process_time()
    row = {"case": name, "scale": scale, "grains": spec.grain_count, "pen_bound": bound}
    try:
        pack = build_pack(spec)
    except Exception as exc:  # noqa: BLE001 - a failed case is a result here
        row.update(failed=f"{type(exc).__name__}: {str(exc)[:160]}", wall_s=time.perf_counter() - t,
                   cpu_s=time.process_time() - c)
        return row
    prov = pack.provenance
    r, act = pack.bounding_radius(), pack.active
    outside = int((~inside_container(pack.container, pack.position[act], r[act], tol=1e-6)).sum())
    above_lid = int((pack.position[act, 2] >= pack.lid.height).sum()) if pack.lid is not None else 0
    row.update(wall_s=time.perf_counter() - t, cpu_s=time.process_time() - c,
               finite=bool(np.isfinite(pack.position).all() and np.isfinite(pack.quaternion).all()),
               pen_over_dmin=prov["max_penetration"] / float(pack.scale.min()),
               speed_over_settle=_final_speed(prov) / prov["solver"]["settle_speed"],
               outside=outside, above_lid=above_lid, warnings=prov.get("mujoco_warnings", {}),
               timestep=prov["solver"]["timestep"], simulated_s=prov["simulated_time"])
    if pack.lid is not None:
        row["lid_force_error"] = pack.lid.force / pack.lid.target_force - 1
    return row


def table(rows: list[dict]) -> str:
    head = (f"{'case':36} {'N':>5} {'wall s':>7} {'cpu s':>7} {'sim s':>6} {'pen/d':>7} {'bound':>5} "
            f"{'v/v_rest':>8} {'out':>4} {'warn':>4}")
    lines = [head, "-" * len(head)]
    for r in rows:
        if "failed" in r:
            lines.append(f"{r['case']:36} {r['grains']:5d} {r['wall_s']:7.1f} {r['cpu_s']:7.1f}  FAILED: {r['failed']}")
            continue
        lines.append(f"{r['case']:36} {r['grains']:5d} {r['wall_s']:7.1f} {r['cpu_s']:7.1f} {r['simulated_s']:6.2f} "
                     f"{r['pen_over_dmin']:7.4f} {r['pen_bound']:5.2f} {r['speed_over_settle']:8.2f} "
                     f"{r['outside'] + r['above_lid']:4d} {len(r['warnings']):4d}"
                     + (f"  lid force {r['lid_force_error']:+.3f}" if "lid_force_error" in r else ""))
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scale", type=float, default=4.0, help="grains = scale x the test's count")
    ap.add_argument("--cases", nargs="+", help="case names (default: all)")
    ap.add_argument("--jobs", type=int, default=1, help="cases run in parallel processes")
    ap.add_argument("--json", help="append each case's row to this JSON-lines file")
    ap.add_argument("--report", metavar="JSONL", help="only print the table of the rows in this file")
    args = ap.parse_args()
    if args.report:
        print(table([json.loads(line) for line in open(args.report) if line.strip()]))
        return
    names = args.cases or list(case_specs(args.scale))
    rows = []
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        for row in pool.map(run_case, names, [args.scale] * len(names)):
            rows.append(row)
            if args.json:
                with open(args.json, "a") as f:
                    f.write(json.dumps(row, default=float) + "\n")
            print(json.dumps(row, default=float), flush=True)
    print(table(rows))


if __name__ == "__main__":
    main()
