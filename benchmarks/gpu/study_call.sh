#!/bin/bash
# One device call of the headline study (issue 17), after the three install calls of
# docs/mjx.md ("Running on a GPU"). Works in /tmp/study, which survives between calls on a
# warm machine (the study and its batch checkpoints resume from it). A fresh machine resumes
# from what an earlier call brought back: put those files in .study_state/ (git-ignored) and
# carry it. Copies the results and checkpoints to $OUT.
#   bash benchmarks/gpu/study_call.sh BUDGET_S [dense_study.py options...]
set -u
budget=${1:-540}; shift || true
export PYTHONPATH=/tmp/site:$PWD
mkdir -p /tmp/study
if [ -d .study_state ] && [ ! -f /tmp/study/log.txt ]; then cp .study_state/* /tmp/study/ 2>/dev/null; fi
nvidia-smi --query-gpu=name,memory.used,memory.total --format=csv,noheader || true
python3 benchmarks/gpu/dense_study.py --study --out /tmp/study --budget-s "$budget" "$@"
rc=$?
for f in /tmp/study/study.csv /tmp/study/study.txt /tmp/study/study_batches.jsonl /tmp/study/log.txt \
         /tmp/study/throughput.jsonl /tmp/study/checkpoint_*.pkl; do
  [ -f "$f" ] && cp "$f" "$OUT"/
done
ls -la /tmp/study | tail -20
exit $rc
