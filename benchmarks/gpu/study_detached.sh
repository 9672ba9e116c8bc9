#!/bin/bash
# The headline study as one detached process that outlives device calls on a warm machine
# (no re-planning between calls; study_call.sh instead restarts from checkpoints each call).
#   bash benchmarks/gpu/study_detached.sh start BUDGET_S [dense_study.py options...]
#   bash benchmarks/gpu/study_detached.sh poll WAIT_S    # wait up to WAIT_S for it to end; copy results
#                                                        # (and the batches' final poses, qpos/) to $OUT
# The run works in /tmp/study; its log is /tmp/study/nohup.txt (Warp's module lines left out here).
# A fresh machine resumes a batch stopped by the deadline from its checkpoint: poll copies
# checkpoint_*.pkl to $OUT; put it in .study_state/ (git-ignored) and carry that folder.
set -u
mode=$1; shift
mkdir -p /tmp/study
copy() {
  for f in /tmp/study/study.csv /tmp/study/study.txt /tmp/study/study_batches.jsonl /tmp/study/log.txt \
           /tmp/study/checkpoint_*.pkl; do
    [ -f "$f" ] && cp "$f" "${OUT:-/tmp}"/
  done
  grep -v '^Module ' /tmp/study/nohup.txt > "${OUT:-/tmp}"/nohup.txt 2>/dev/null
  # the finished batches' final poses (float32, ~1 MB a 16-world batch of 2500 grains), for
  # benchmarks/gpu/gpu_poses_on_cpu.py
  if ls /tmp/study/qpos/*.npz >/dev/null 2>&1; then
    mkdir -p "${OUT:-/tmp}"/qpos && cp /tmp/study/qpos/*.npz "${OUT:-/tmp}"/qpos/
  fi
}
if [ "$mode" = start ]; then
  budget=$1; shift
  if [ -d .study_state ] && [ ! -f /tmp/study/log.txt ]; then cp .study_state/* /tmp/study/ 2>/dev/null; fi
  PYTHONPATH=/tmp/site:$PWD setsid nohup python3 benchmarks/gpu/dense_study.py --study --out /tmp/study \
      --budget-s "$budget" "$@" > /tmp/study/nohup.txt 2>&1 < /dev/null &
  echo $! > /tmp/study/pid
  echo "started pid $(cat /tmp/study/pid)"
else
  wait_s=$1
  end=$((SECONDS + wait_s))
  while kill -0 "$(cat /tmp/study/pid)" 2>/dev/null && [ $SECONDS -lt $end ]; do sleep 5; done
  kill -0 "$(cat /tmp/study/pid)" 2>/dev/null && echo "still running" || echo "finished"
  copy
  grep -v '^Module ' /tmp/study/nohup.txt | tail -15
  nvidia-smi --query-gpu=name,memory.used,memory.total,utilization.gpu --format=csv,noheader
fi
