"""Interior porosity against Perlin amplitude on both backends: the GPU study's rows and their
CPU twins, amplitude by amplitude, with the offset GPU - CPU pooled over every amplitude.

Reads the 'ok' rows of one size distribution (``--kind``) from study CSVs (``dense_study.py
--study``; each file is one GPU series) and from ``cpu_twin.py`` JSON lines (any number of
files; each row names its amplitude; a seed met twice at one amplitude counts once, from the
first file that has it; files whose rows differ in grains, preset or solver cap are refused,
exit 2). Prints a Markdown table: per amplitude, each side's mean with its 95 % interval
(Student t), the mean paired difference GPU - CPU (seeds on both sides) with its interval and
paired t test; then, per GPU series, every pair of every amplitude pooled (the backends' offset
with the most pairs behind it), a one-way ANOVA of the paired differences by amplitude (does
the offset depend on the amplitude?), and each side's fall from the smallest to the largest
amplitude (difference of means, Welch interval).

    python benchmarks/gpu/amplitude_curve.py --kind lognormal \\
        --gpu benchmarks/gpu/results/study_own_libraries.csv \\
        --cpu benchmarks/gpu/results/cpu_twin_lognormal_2500_a*_quiet.jsonl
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

from compare_backends import unit_rows  # noqa: E402
from dense_study import ci95, read_rows  # noqa: E402


class MixedSettings(ValueError):
    """CPU rows made with different grain counts, presets or solver iteration caps."""


def twin_curve(paths: list[Path], kind: str) -> dict[float, dict[int, float]]:
    """{amplitude: {seed: interior porosity}} of the 'ok' CPU-twin rows of one kind.

    Raises MixedSettings where the rows' (grains, preset, iterations) differ (iterations None:
    the preset's cap).
    """
    curve: dict[float, dict[int, float]] = {}
    settings = set()
    for path in paths:
        for line in open(path):
            r = json.loads(line) if line.strip() else None
            if not r or r.get("status") != "ok" or r.get("kind", kind) != kind:
                continue
            settings.add((r.get("grains"), r.get("preset"), r.get("iterations")))
            curve.setdefault(round(float(r["amplitude"]), 6), {}).setdefault(int(r["seed"]), float(r["porosity_interior"]))
    if len(settings) > 1:
        raise MixedSettings(f"--cpu rows mix (grains, preset, iterations) {sorted(settings, key=str)} "
                            "(iterations None: the preset's); give files made with one setting")
    return dict(sorted(curve.items()))


def gpu_curve(path: Path, kind: str) -> dict[float, dict[int, float]]:
    """{amplitude: {seed: interior porosity}} of one study CSV's 'ok' rows of one kind."""
    rows = read_rows(path)
    amps = sorted({round(float(r["amplitude"]), 6) for r in rows if r["kind"] == kind})
    curve = {a: unit_rows(rows, kind, a) for a in amps}
    return {a: seeds for a, seeds in curve.items() if seeds}


def fmt(m: float, h: float, n: int) -> str:
    """'mean +- half (n)', or '-' for no values."""
    if n == 0:
        return "-"
    return f"{m:.4f} ({n})" if n == 1 else f"{m:.4f} +- {h:.4f} ({n})"


def paired(gpu: dict[int, float], cpu: dict[int, float]) -> np.ndarray:
    """GPU - CPU of the seeds on both sides, in seed order."""
    return np.array([gpu[s] - cpu[s] for s in sorted(set(gpu) & set(cpu))])


def fall(curve: dict[float, dict[int, float]]) -> tuple[float, float, float, float] | None:
    """(first amplitude, last amplitude, mean difference last - first, its Welch 95 % half-width)."""
    if len(curve) < 2:
        return None
    a0, a1 = min(curve), max(curve)
    x, y = list(curve[a0].values()), list(curve[a1].values())
    if min(len(x), len(y)) < 2:
        return None
    ci = stats.ttest_ind(y, x, equal_var=False).confidence_interval(0.95)
    return a0, a1, float(np.mean(y) - np.mean(x)), float((ci.high - ci.low) / 2)


def report(gpu_path: Path, gpu: dict, cpu: dict) -> None:
    """The table and the pooled lines of one GPU series against the CPU twins."""
    print(f"\nGPU: {gpu_path}")
    print("| amplitude | GPU | CPU | GPU - CPU, paired by seed | pairs (positive) | paired p |")
    print("|---:|---:|---:|---:|---:|---:|")
    groups = []
    for a in sorted(set(gpu) | set(cpu)):
        g, c = gpu.get(a, {}), cpu.get(a, {})
        d = paired(g, c)
        dm, dh, dn = ci95(d)
        p = float(stats.ttest_1samp(d, 0.0).pvalue) if dn > 1 else math.nan
        cell = "-" if dn == 0 else (f"{dm:+.4f}" if dn == 1 else f"{dm:+.4f} +- {dh:.4f}")
        print(f"| {a:g} | {fmt(*ci95(list(g.values())))} | {fmt(*ci95(list(c.values())))} | {cell} | "
              f"{dn} ({int((d > 0).sum())}) | {p:.3g} |")
        if dn:
            groups.append(d)
    pooled = np.concatenate(groups) if groups else np.array([])
    if len(pooled) > 1:
        m, h, n = ci95(pooled)
        p = float(stats.ttest_1samp(pooled, 0.0).pvalue)
        print(f"pooled over {len(groups)} amplitudes: GPU - CPU {m:+.4f} +- {h:.4f} ({n} pairs, "
              f"{int((pooled > 0).sum())} positive), p = {p:.3g}")
    several = [d for d in groups if len(d) > 1]
    if len(several) > 1:
        print(f"the offset by amplitude (one-way ANOVA of the paired differences, {len(several)} amplitudes "
              f"with 2+ pairs): p = {float(stats.f_oneway(*several).pvalue):.3g}")
    for name, curve in (("GPU", gpu), ("CPU", cpu)):
        f = fall(curve)
        if f:
            print(f"{name}: amplitude {f[0]:g} to {f[1]:g}: {f[2]:+.4f} +- {f[3]:.4f} (Welch 95 % interval)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kind", required=True, choices=("monodisperse", "lognormal"))
    ap.add_argument("--gpu", type=Path, nargs="+", required=True, help="study CSVs, one series each")
    ap.add_argument("--cpu", type=Path, nargs="+", required=True, help="cpu_twin.py JSON lines")
    args = ap.parse_args(argv)
    for p in [*args.gpu, *args.cpu]:
        if not p.is_file():
            ap.error(f"{p}: no such file")
    try:
        cpu = twin_curve(args.cpu, args.kind)
    except MixedSettings as e:
        ap.error(str(e))
    if not cpu:
        ap.error(f"--cpu: no 'ok' rows of kind {args.kind!r}")
    print(f"{args.kind}: CPU twins from {len(args.cpu)} files, amplitudes {', '.join(f'{a:g}' for a in cpu)}")
    for path in args.gpu:
        report(path, gpu_curve(path, args.kind), cpu)
    return 0


if __name__ == "__main__":
    sys.exit(main())
