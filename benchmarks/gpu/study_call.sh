#!/bin/bash
# One device call of the headline study (issue 17), after the three install calls of
# docs/mjx.md ("Running on a GPU"). Works in /tmp/study, which survives between calls on a
# warm machine (the study and its checkpoints resume from it), and copies the results to $OUT.
#   bash benchmarks/gpu/study_call.sh BUDGET_S [dense_study.py options...]
set -u
budget=${1:-540}; shift || true
export PYTHONPATH=/tmp/site:$PWD
mkdir -p /tmp/study
nvidia-smi --query-gpu=name,memory.used,memory.total --format=csv,noheader || true
python3 benchmarks/gpu/dense_study.py --study --out /tmp/study --budget-s "$budget" "$@"
rc=$?
for f in study.csv study.txt study_batches.jsonl log.txt cpu_rate.json throughput.jsonl; do
  [ -f /tmp/study/$f ] && cp /tmp/study/$f "$OUT"/
done
ls -la /tmp/study /tmp/study/qpos | tail -20
exit $rc
