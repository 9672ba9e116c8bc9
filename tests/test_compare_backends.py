"""benchmarks/gpu/compare_backends.py: GPU study rows against CPU twins by seed, and a second
CPU run (another solver cap) against the first, with exact paired differences."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks" / "gpu"))
from compare_backends import compare, main  # noqa: E402


def write_twins(path, values, failed_seed=None, cpu_s=100.0):
    rows = [{"seed": s, "status": "ok", "porosity_interior": v, "cpu_s": cpu_s} for s, v in values.items()]
    if failed_seed is not None:
        rows.append({"seed": failed_seed, "status": "LayerNotSettled"})
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))


def test_a_second_cpu_run_is_paired_by_seed_with_the_first(tmp_path, capsys):
    gpu = tmp_path / "study.csv"
    gpu.write_text("kind,amplitude,seed,status,porosity_interior\n"
                   "lognormal,1.0,1,ok,0.275\nlognormal,1.0,2,ok,0.272\nlognormal,1.0,3,ok,0.270\n"
                   "lognormal,0.4,1,ok,0.290\n")
    cap50, cap200 = tmp_path / "cap50.jsonl", tmp_path / "cap200.jsonl"
    write_twins(cap50, {1: 0.270, 2: 0.268, 3: 0.266})
    write_twins(cap200, {1: 0.272, 2: 0.271}, failed_seed=3)    # a failed pack does not count
    assert main(["--kind", "lognormal", "--amplitude", "1.0", "--gpu", str(gpu), "--cpu", str(cap50), str(cap200)]) == 0
    out = capsys.readouterr().out
    assert f"CPU: {cap200} against {cap50}" in out
    tail = out.split(f"CPU: {cap200} against {cap50}")[1]
    assert "| 1 | 0.27200 | 0.27000 | +0.00200 |" in tail and "| 2 | 0.27100 | 0.26800 | +0.00300 |" in tail
    assert "| 3 |" not in tail
    assert "paired by seed: +0.0025" in tail and "(2 pairs, 2 positive)" in tail
    # GPU against each CPU file: 3 pairs against cap 50, 2 against cap 200
    assert "GPU 0.2723 +- " in out and out.count("(3 pairs, 3 positive)") == 1 and out.count("(2 pairs, 2 positive)") == 2


def test_the_paired_difference_and_welch_test_are_exact():
    r = compare({1: 0.30, 2: 0.31, 3: 0.32}, {1: 0.29, 2: 0.31, 3: 0.30})
    assert r["paired"][0] == pytest.approx(0.01) and r["paired"][2] == 3
    assert r["gpu"][0] == pytest.approx(0.31) and r["cpu"][0] == pytest.approx(0.30)
    assert 0.0 < r["welch_p"] < 1.0 and r["sd"][0] == pytest.approx(0.01)


def test_a_missing_cpu_file_is_one_line_and_exit_2(tmp_path, capsys):
    gpu = tmp_path / "study.csv"
    gpu.write_text("kind,amplitude,seed,status,porosity_interior\nlognormal,1.0,1,ok,0.275\n")
    with pytest.raises(SystemExit) as e:
        main(["--kind", "lognormal", "--amplitude", "1", "--gpu", str(gpu), "--cpu", str(tmp_path / "none.jsonl")])
    assert e.value.code == 2 and "none.jsonl: no such file" in capsys.readouterr().err


def test_a_second_cpu_run_reports_its_cost_seed_by_seed(tmp_path, capsys):
    gpu = tmp_path / "study.csv"
    gpu.write_text("kind,amplitude,seed,status,porosity_interior\nlognormal,1.0,1,ok,0.275\n")
    cap50, cap200 = tmp_path / "cap50.jsonl", tmp_path / "cap200.jsonl"
    cap50.write_text("".join(json.dumps(r) + "\n" for r in [
        {"seed": 1, "status": "ok", "porosity_interior": 0.270, "cpu_s": 100.0, "steps": 1000, "rattles": ["pour"]},
        {"seed": 2, "status": "ok", "porosity_interior": 0.268, "cpu_s": 200.0},    # an older row: no steps
        {"seed": 3, "status": "ok", "porosity_interior": 0.266, "cpu_s": 100.0}]))
    cap200.write_text("".join(json.dumps(r) + "\n" for r in [
        {"seed": 1, "status": "ok", "porosity_interior": 0.272, "cpu_s": 150.0, "steps": 990, "rattles": []},
        {"seed": 2, "status": "ok", "porosity_interior": 0.271, "cpu_s": 220.0, "steps": 1010, "rattles": []}]))
    assert main(["--kind", "lognormal", "--amplitude", "1.0", "--gpu", str(gpu), "--cpu", str(cap50), str(cap200)]) == 0
    out = capsys.readouterr().out
    assert "| 1 | 150 | 100 | 1.50 | 990 | 1000 | 0 / 1 |" in out
    assert "| 2 | 220 | 200 | 1.10 | 1010 | - | 0 / - |" in out
    assert "| 3 | 150" not in out
    assert "CPU s this / first: median 1.30 (min 1.10, max 1.50; 2 seeds)" in out
