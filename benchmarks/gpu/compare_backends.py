"""GPU study rows against their CPU twins: one study unit's interior porosity on both backends.

Reads the GPU rows of one (kind, amplitude) from study CSVs (``dense_study.py --study``) and
the CPU twins' JSON lines (``cpu_twin.py``, the same seeds on backend 'cpu'), and prints, for
each GPU file: the pairs by seed, each side's mean with its 95 % interval (Student t), the
difference of the means (Welch's t test), the mean paired difference GPU - CPU (paired t
test, seeds present on both sides), and the ratio of the one-pack standard deviations (F test,
two-sided). With several GPU files, each later one is then compared with the first in the
same way, and each later CPU file with the first CPU file (``this`` - ``first``, e.g. another
solver cap against the preset's), with their CPU seconds, steps and rattle warnings paired by
seed. Only rows with status 'ok' count.

    python benchmarks/gpu/compare_backends.py --kind lognormal --amplitude 1.0 \\
        --gpu benchmarks/gpu/results/study.csv benchmarks/gpu/results/study_own_libraries.csv \\
        --cpu benchmarks/gpu/results/cpu_twin_lognormal_2500_a1.0.jsonl
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
from scipy import stats

sys.path.insert(0, str(Path(__file__).resolve().parent))

from dense_study import ci95, read_rows  # noqa: E402


def unit_rows(rows: list[dict], kind: str, amplitude: float) -> dict[int, float]:
    """{seed: interior porosity} of the 'ok' rows of one unit among a study CSV's rows."""
    return {int(r["seed"]): float(r["porosity_interior"]) for r in rows
            if r["kind"] == kind and math.isclose(float(r["amplitude"]), amplitude) and r["status"] == "ok"}


def gpu_rows(path: Path, kind: str, amplitude: float) -> dict[int, float]:
    """{seed: interior porosity} of the 'ok' rows of one unit in a study CSV."""
    return unit_rows(read_rows(path), kind, amplitude)


def cpu_records(path: Path) -> dict[int, dict]:
    """{seed: row} of the 'ok' rows of a cpu_twin.py JSON-lines file."""
    rows = [json.loads(line) for line in open(path) if line.strip()]
    return {int(r["seed"]): r for r in rows if r.get("status") == "ok"}


def compare(gpu: dict[int, float], cpu: dict[int, float]) -> dict:
    """Means, intervals and tests of two {seed: porosity} samples (see the module docstring)."""
    g, c = np.array(list(gpu.values())), np.array(list(cpu.values()))
    both = sorted(set(gpu) & set(cpu))
    diff = np.array([gpu[s] - cpu[s] for s in both])
    out = {"gpu": ci95(g), "cpu": ci95(c), "pairs": [(s, gpu[s], cpu[s]) for s in both]}
    out["welch_p"] = float(stats.ttest_ind(g, c, equal_var=False).pvalue) if min(len(g), len(c)) > 1 else math.nan
    out["paired"] = ci95(diff)
    out["paired_p"] = float(stats.ttest_1samp(diff, 0.0).pvalue) if len(diff) > 1 else math.nan
    if min(len(g), len(c)) > 1:
        f = float(g.std(ddof=1) ** 2 / c.std(ddof=1) ** 2)
        tail = stats.f.cdf(f, len(g) - 1, len(c) - 1)
        out["sd"] = (float(g.std(ddof=1)), float(c.std(ddof=1)))
        out["f_p"] = float(2 * min(tail, 1 - tail))
    return out


def print_pairs(title: str, a_name: str, b_name: str, r: dict) -> None:
    """One comparison (:func:`compare`) as a Markdown table of the pairs and three summary lines."""
    print(f"\n{title}")
    print(f"| seed | {a_name} | {b_name} | {a_name} - {b_name} |\n|---:|---:|---:|---:|")
    for s, a, b in r["pairs"]:
        print(f"| {s} | {a:.5f} | {b:.5f} | {a - b:+.5f} |")
    (gm, gh, gn), (cm, ch, cn), (dm, dh, dn) = r["gpu"], r["cpu"], r["paired"]
    print(f"{a_name} {gm:.4f} +- {gh:.4f} ({gn}); {b_name} {cm:.4f} +- {ch:.4f} ({cn}); "
          f"difference {gm - cm:+.4f}, Welch p = {r['welch_p']:.3g}")
    positive = int((np.array([a - b for _, a, b in r["pairs"]]) > 0).sum())
    print(f"paired by seed: {dm:+.4f} +- {dh:.4f} ({dn} pairs, {positive} positive), p = {r['paired_p']:.3g}")
    if "sd" in r:
        print(f"one pack's SD: {a_name} {r['sd'][0]:.4f}, {b_name} {r['sd'][1]:.4f}, F test p = {r['f_p']:.3g}")


def print_costs(this: dict[int, dict], first: dict[int, dict]) -> None:
    """CPU seconds, steps and rattle warnings of two CPU runs, paired by seed, and the median of
    the per-seed CPU ratios (meaningful only where both ran on one machine at the same time)."""
    def cell(row, key):
        v = row.get(key)
        return "-" if v is None else (str(len(v)) if isinstance(v, list) else f"{v:.0f}")
    print("| seed | CPU s this | CPU s first | this / first | steps this | steps first | rattle warnings this / first |")
    print("|---:|---:|---:|---:|---:|---:|---|")
    ratios = []
    for s in sorted(set(this) & set(first)):
        a, b = this[s], first[s]
        ratios.append(a["cpu_s"] / b["cpu_s"])
        print(f"| {s} | {a['cpu_s']:.0f} | {b['cpu_s']:.0f} | {ratios[-1]:.2f} | {cell(a, 'steps')} | "
              f"{cell(b, 'steps')} | {cell(a, 'rattles')} / {cell(b, 'rattles')} |")
    if ratios:
        print(f"CPU s this / first: median {np.median(ratios):.2f} (min {min(ratios):.2f}, max {max(ratios):.2f}; "
              f"{len(ratios)} seeds)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kind", required=True, choices=("monodisperse", "lognormal"))
    ap.add_argument("--amplitude", type=float, required=True)
    ap.add_argument("--gpu", type=Path, nargs="+", required=True, help="study CSVs")
    ap.add_argument("--cpu", type=Path, nargs="+", required=True,
                    help="cpu_twin.py JSON lines; each later file is also compared with the first (e.g. another "
                         "solver cap against the preset's)")
    args = ap.parse_args(argv)
    for p in [*args.gpu, *args.cpu]:
        if not p.is_file():
            ap.error(f"{p}: no such file")
    cpus, records = {}, {}
    for path in args.cpu:
        records[path] = cpu_records(path)
        cpus[path] = {seed: float(r["porosity_interior"]) for seed, r in records[path].items()}
        if len(cpus[path]) == 0:
            ap.error(f"{path}: no 'ok' rows")
    for path, cpu in cpus.items():
        print(f"{args.kind} amplitude {args.amplitude:g}; CPU: {path} ({len(cpu)} packs)")
        for gpath in args.gpu:
            gpu = gpu_rows(gpath, args.kind, args.amplitude)
            if len(gpu) == 0:
                print(f"\n{gpath}: no 'ok' rows of this unit")
                continue
            print_pairs(f"GPU: {gpath} ({len(gpu)} packs)", "GPU", "CPU", compare(gpu, cpu))
        print()
    first = gpu_rows(args.gpu[0], args.kind, args.amplitude)
    for path in args.gpu[1:]:                 # the GPU runs against the first (e.g. shared against own grains)
        other = gpu_rows(path, args.kind, args.amplitude)
        if len(first) > 1 and len(other) > 1:
            r = compare(other, first)
            print(f"{path} against {args.gpu[0]}: {r['gpu'][0] - r['cpu'][0]:+.4f} (Welch p = {r['welch_p']:.3g}); "
                  f"paired by seed {r['paired'][0]:+.4f} +- {r['paired'][1]:.4f} (p = {r['paired_p']:.3g}); "
                  f"SD {r['sd'][0]:.4f} against {r['sd'][1]:.4f} (F test p = {r['f_p']:.3g})")
    base = args.cpu[0]
    for path in args.cpu[1:]:                 # the CPU runs against the first (e.g. CG cap 200 against 50)
        print_pairs(f"CPU: {path} against {base}", "this", "first", compare(cpus[path], cpus[base]))
        print()
        print_costs(records[path], records[base])
    return 0

if __name__ == "__main__":
    sys.exit(main())
