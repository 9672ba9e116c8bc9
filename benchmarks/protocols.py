"""Cost of the compaction protocols and the porosity each reaches (issue 4).

Builds packs of N monodisperse 1 cm grains (spheres, and Perlin grains of amplitude 0.2),
friction 0.5, in an auto-sized box of proportions 1:1:1.5 (--height-ratio), with each protocol ('loose':
pour, rest; 'dense': pour, shake until plateau, rest; 'compacted': pour, shake, press with
the lid at 1 kPa, rest) and the 'balanced' solver preset, and prints per protocol the wall
time (total and per phase), the simulated time, the interior porosity (particula_mj.sim.
monitor: 2 mean diameters away from walls, floor and top surface), the shaking time and why
it stopped, the lid's force error and the deepest contact. On a shared machine the process's
CPU time ("cpu s": MuJoCo runs on one thread) is the steadier measure of cost. With several seeds (--repeats, --seeds) the row is the
median run by CPU time. A layer gets at most 20 s simulated to come to
rest; a run that does not is reported as failed.

    python benchmarks/protocols.py --sizes 500 --shapes sphere perlin --repeats 3 --json out.json
    python benchmarks/protocols.py --sizes 2000 --repeats 1
"""

from __future__ import annotations

import argparse
import json
import platform
import time

import numpy as np

from particula_mj import spec as S
from particula_mj.sim.monitor import pack_interior
from particula_mj.errors import LayerNotSettled, SimulationDiverged
from particula_mj.sim.protocol import build_pack

D = 0.01


def protocol_spec(n: int, shape: str, protocol: str, seed: int, height_ratio: float = 1.5,
                  max_layer_time: float = 20.0) -> S.PackSpec:
    if shape == "sphere":
        grain = S.GrainShape(kind="sphere")
    else:
        grain = S.GrainShape(kind="perlin", amplitude=0.2, unique_shapes=32)
    group = S.GrainGroup(shape=grain, size=S.SizeDistribution(kind="constant", diameter=D), friction=0.5)
    return S.PackSpec(grain_count=n, seed=seed, protocol=protocol,
                      layers=(S.Layer(groups=(group,), rest_time=0.2),),
                      container=S.Container(kind="box", size=(1.0, 1.0, height_ratio)),
                      lid=S.Lid(enabled=protocol == "compacted", pressure=1000.0),
                      solver=S.SolverSettings(max_layer_time=max_layer_time))


def run(n: int, shape: str, protocol: str, seed: int, height_ratio: float = 1.5) -> dict:
    t, c = time.perf_counter(), time.process_time()
    try:
        pack = build_pack(protocol_spec(n, shape, protocol, seed, height_ratio))
    except (LayerNotSettled, SimulationDiverged) as exc:
        return {"n": n, "shape": shape, "protocol": protocol, "seed": seed, "failed": str(exc),
                "wall_s": time.perf_counter() - t, "cpu_s": time.process_time() - c}
    wall, cpu = time.perf_counter() - t, time.process_time() - c
    prov = pack.provenance
    w = prov["wall_time"]
    interior = pack_interior(pack)
    row = {"n": n, "shape": shape, "protocol": protocol, "seed": seed, "wall_s": wall, "cpu_s": cpu,
           "pour_s": sum(v for k, v in w.items() if k.startswith("layer")), "shake_s": w.get("shake", 0.0),
           "press_s": w.get("press", 0.0), "mj_step_s": w["mj_step"], "sim_s": prov["simulated_time"],
           "steps": prov["steps"], "porosity": interior.porosity, "interior_grains": interior.grains,
           "max_pen_over_d": prov["max_penetration"] / D, "unsupported": prov["unsupported_grains"],
           "timestep": prov["solver"]["timestep"], "cone": prov["solver"]["cone"],
           "solimp": list(prov["solver"]["solimp"]), "shaken_s": None, "stop": None, "porosity_before_shaking": None, "lid_force_error": None,
           "lid_max_pen_over_d": None}
    for layer in prov["layers"]:
        if "protocol_shake" in layer:
            s = layer["protocol_shake"]
            row.update(shaken_s=s["time"], stop=s["reason"], porosity_before_shaking=1 - s["solid_fraction_before"],
                       escaped=s["escaped"], shake_max_pen_over_d=s.get("max_penetration", float("nan")) / D)
        if "press" in layer:
            row.update(lid_force_error=pack.lid.force / pack.lid.target_force - 1,
                       lid_max_pen_over_d=layer["press"]["max_penetration"] / D)
    return row


def fmt(v, spec):
    return format(v, spec) if v is not None else "-"


HEADER = (f"{'shape':7} {'N':>5} {'protocol':10} {'wall s':>8} {'cpu s':>8} {'pour s':>7} {'shake s':>7} {'press s':>7} "
          f"{'sim s':>6} {'shaken':>6} {'stop':>8} {'por.0':>6} {'porosity':>8} {'lid err':>8} {'pen/d':>6}")


def table_line(rows: list[dict]) -> str:
    """One table line for the runs of one (shape, N, protocol): the median run by CPU time,
    the median porosity, and the porosity range when there are several seeds."""
    shape, n, protocol = rows[0]["shape"], rows[0]["n"], rows[0]["protocol"]
    failed = [r for r in rows if "failed" in r]
    ok = [r for r in rows if "failed" not in r]
    fail_note = "".join(f"  (seed {r['seed']} FAILED: {r['failed']})" for r in failed)
    if not ok:
        return f"{shape:7} {n:5d} {protocol:10} {'-':>8} {'-':>8}" + fail_note
    med = ok[int(np.argsort([x["cpu_s"] for x in ok])[len(ok) // 2])]
    por = [x["porosity"] for x in ok]
    return (f"{shape:7} {n:5d} {protocol:10} {med['wall_s']:8.1f} {med['cpu_s']:8.1f} {med['pour_s']:7.1f} {med['shake_s']:7.1f} "
            f"{med['press_s']:7.1f} {med['sim_s']:6.2f} {fmt(med['shaken_s'], '6.2f')} {med['stop'] or '-':>8} "
            f"{fmt(med['porosity_before_shaking'], '6.3f')} {np.median(por):8.4f} "
            f"{fmt(med['lid_force_error'], '+8.4f')} {med['max_pen_over_d']:6.3f}"
            + (f"  (porosity over {len(por)} seeds: {min(por):.4f}-{max(por):.4f})" if len(por) > 1 else "") + fail_note)


def report(path: str) -> None:
    """Print the table from a JSON-lines file of runs (e.g. runs made in parallel)."""
    rows = [json.loads(line) for line in open(path) if line.strip()]
    groups: dict[tuple, list[dict]] = {}
    order = {"loose": 0, "dense": 1, "compacted": 2}
    for r in rows:
        groups.setdefault((r["shape"], r["n"], order.get(r["protocol"], 9), r["protocol"]), []).append(r)
    print(HEADER)
    for key in sorted(groups):
        print(table_line(groups[key]))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[500, 2000])
    ap.add_argument("--shapes", nargs="+", default=["sphere", "perlin"])
    ap.add_argument("--protocols", nargs="+", default=["loose", "dense", "compacted"])
    ap.add_argument("--repeats", type=int, default=1, help="seeds 0 .. repeats-1")
    ap.add_argument("--seeds", type=int, nargs="+", help="these seeds instead of --repeats")
    ap.add_argument("--height-ratio", type=float, default=1.5, help="container height / width (auto-sized)")
    ap.add_argument("--json", help="append every run to this file (one JSON object a line)")
    ap.add_argument("--report", metavar="JSONL", help="only print the table of the runs in this file")
    args = ap.parse_args()
    if args.report:
        return report(args.report)
    seeds = args.seeds if args.seeds is not None else list(range(args.repeats))
    print(f"# {platform.processor() or platform.machine()}, {platform.python_version()}")
    print(HEADER, flush=True)
    for shape in args.shapes:
        for n in args.sizes:
            for protocol in args.protocols:
                rows = []
                for seed in seeds:
                    row = run(n, shape, protocol, seed=seed, height_ratio=args.height_ratio)
                    if args.json:
                        with open(args.json, "a") as f:
                            f.write(json.dumps(row) + "\n")
                    rows.append(row)
                print(table_line(rows), flush=True)


if __name__ == "__main__":
    main()
