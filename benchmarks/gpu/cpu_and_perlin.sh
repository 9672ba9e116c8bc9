#!/bin/bash
# One device call (after .gpu1-.gpu3 are installed; see docs/mjx.md): the CPU benchmarks that
# need many cores, run one process per case on the host's cores, beside the GPU's Perlin plan.
#   bash benchmarks/gpu/cpu_and_perlin.sh OUT_DIR DEADLINE_S
# (a) benchmarks/pour.py, one process per (shape, N);  (b) benchmarks/stability.py --scale 4,
# 6 cases at a time;  (c) benchmarks/realizations.py --grains perlin (impl='warp') in the
# foreground; (d) the 16-process CPU pool for Perlin grains once (a)-(c) are done. Whatever is
# still running at the deadline is killed; finished rows are already in OUT_DIR.
set -u
out=${1:-out}; limit=${2:-560}
export PYTHONPATH=/tmp/site:$PWD
mkdir -p "$out/pour" "$out/stability"
t0=$(date +%s)
pids=()
for s in sphere perlin; do for n in 250 500 1000 2000; do
  timeout $((limit - 100)) python3 benchmarks/pour.py --sizes $n --shapes $s --json "$out/pour/${s}_$n.json" \
    > "$out/pour/${s}_$n.txt" 2>&1 & pids+=($!)
done; done
timeout $((limit - 100)) python3 benchmarks/stability.py --scale 4 --jobs 6 --json "$out/stability/stability.jsonl" \
  > "$out/stability/stability.txt" 2>&1 & pids+=($!)
timeout $((limit - 130)) python3 benchmarks/realizations.py --grains perlin --no-cpu --budget-s 260 --cap-s 15 \
  --plan warp:100:1,warp:100:64,warp:100:256,warp:250:64,warp:250:256,warp:500:64,warp:500:256,warp:1000:64,warp:1000:256,warp:1000:1,warp:250:1,warp:500:1,jax:100:8 \
  --out "$out" > "$out/realizations_gpu_perlin.log" 2>&1
wait "${pids[@]}"
left=$(( limit - ($(date +%s) - t0) - 10 ))
[ "$left" -gt 30 ] && timeout "$left" python3 benchmarks/realizations.py --grains perlin --cpu-pool 16 --out "$out" \
  > "$out/cpu_pool_perlin.log" 2>&1
tail -25 "$out/realizations_gpu_perlin.log"; cat "$out"/pour/*.txt; tail -14 "$out/stability/stability.txt"; cat "$out/cpu_pool_perlin.log"
