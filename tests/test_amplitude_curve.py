"""benchmarks/gpu/amplitude_curve.py: porosity against amplitude on both backends, the offset
GPU - CPU amplitude by amplitude and pooled, exact on made-up rows."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks" / "gpu"))
from amplitude_curve import MixedSettings, fall, main, twin_curve  # noqa: E402


def write_twins(path, amplitude, values, **extra):
    rows = [{"seed": s, "status": "ok", "kind": "lognormal", "amplitude": amplitude, "grains": 2500,
             "preset": "balanced", "porosity_interior": v, **extra} for s, v in values.items()]
    rows.append({"seed": 99, "status": "LayerNotSettled", "kind": "lognormal", "amplitude": amplitude})
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))


def study_csv(path, rows):
    path.write_text("kind,amplitude,seed,status,porosity_interior\n"
                    + "".join(f"lognormal,{a},{s},ok,{v}\n" for a, s, v in rows)
                    + "monodisperse,0.0,1,ok,0.5\n")


def test_the_pooled_offset_pairs_every_amplitude_by_seed(tmp_path, capsys):
    a0, a1 = tmp_path / "a0.jsonl", tmp_path / "a1.jsonl"
    write_twins(a0, 0.0, {1: 0.300, 2: 0.302, 3: 0.304})
    write_twins(a1, 1.0, {1: 0.268, 2: 0.270})
    gpu = tmp_path / "study.csv"
    # offsets: +0.004, +0.002, +0.003 at 0; +0.001, +0.005 at 1.0 -> pooled mean +0.003 over 5 pairs
    study_csv(gpu, [(0.0, 1, 0.304), (0.0, 2, 0.304), (0.0, 3, 0.307), (1.0, 1, 0.269), (1.0, 2, 0.275),
                    (0.4, 1, 0.285)])
    assert main(["--kind", "lognormal", "--gpu", str(gpu), "--cpu", str(a0), str(a1)]) == 0
    out = capsys.readouterr().out
    assert "| 0 | 0.3050 +- " in out and "| 0.3020 +- " in out and "| +0.0030 +- " in out and "| 3 (3) |" in out
    assert "| 0.4 | 0.2850 (1) | - | - | 0 (0) |" in out
    half = 2.776 * np.std([0.004, 0.002, 0.003, 0.001, 0.005], ddof=1) / np.sqrt(5)
    assert f"pooled over 2 amplitudes: GPU - CPU +0.0030 +- {half:.4f} (5 pairs, 5 positive)" in out
    assert "CPU: amplitude 0 to 1: -0.0330 +- 0.0050" in out and "GPU: amplitude 0 to 1: -0.0330 +- " in out


def test_a_seed_met_twice_counts_once_from_the_first_file(tmp_path):
    first, again = tmp_path / "first.jsonl", tmp_path / "again.jsonl"
    write_twins(first, 1.0, {1: 0.27, 2: 0.28})
    write_twins(again, 1.0, {2: 0.50, 3: 0.29})
    assert twin_curve([first, again], "lognormal") == {1.0: {1: 0.27, 2: 0.28, 3: 0.29}}


def test_rows_made_with_another_solver_cap_are_refused(tmp_path, capsys):
    cap50, cap200 = tmp_path / "cap50.jsonl", tmp_path / "cap200.jsonl"
    write_twins(cap50, 1.0, {1: 0.27})
    write_twins(cap200, 0.4, {1: 0.28}, iterations=200)
    with pytest.raises(MixedSettings):
        twin_curve([cap50, cap200], "lognormal")
    gpu = tmp_path / "study.csv"
    study_csv(gpu, [(1.0, 1, 0.27)])
    with pytest.raises(SystemExit) as e:
        main(["--kind", "lognormal", "--gpu", str(gpu), "--cpu", str(cap50), str(cap200)])
    assert e.value.code == 2 and "mix (grains, preset, iterations)" in capsys.readouterr().err


def test_the_fall_is_the_difference_of_the_end_amplitudes_means_with_welchs_interval():
    a0, a1, d, half = fall({0.0: {1: 0.30, 2: 0.31}, 0.5: {1: 0.29}, 1.0: {1: 0.27, 2: 0.27, 3: 0.28}})
    assert (a0, a1) == (0.0, 1.0) and d == pytest.approx(0.2733333 - 0.305, abs=1e-6)
    vx, vy = np.var([0.30, 0.31], ddof=1) / 2, np.var([0.27, 0.27, 0.28], ddof=1) / 3
    assert half > 1.96 * np.sqrt(vx + vy)          # Student t with Welch's few degrees of freedom
    assert fall({0.0: {1: 0.3}}) is None
