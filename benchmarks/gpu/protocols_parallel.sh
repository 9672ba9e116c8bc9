#!/bin/bash
# Run benchmarks/protocols.py as one process per (shape, N, protocol, seed) on a many-core host
# (e.g. the device machine's 16 CPU cores), longest jobs first, and print the table.
#   bash benchmarks/gpu/protocols_parallel.sh OUT_DIR JOBS TIME_LIMIT_S
# Each finished run is appended to OUT_DIR/protocols.jsonl; a run still going at the time
# limit is killed and reported as "not finished" in OUT_DIR/unfinished.txt.
set -u
out=${1:-out}; jobs=${2:-15}; limit=${3:-540}
mkdir -p "$out"
tasks=$(mktemp)
for shape in perlin sphere; do for p in compacted dense loose; do echo "$shape 2000 $p 0"; done; done > "$tasks"
for seed in 0 1 2; do for shape in perlin sphere; do for p in compacted dense loose; do echo "$shape 500 $p $seed"; done; done; done >> "$tasks"
export out deadline=$(( $(date +%s) + limit ))
xargs -P "$jobs" -L 1 bash -c \
  'rem=$(( deadline - $(date +%s) )); [ "$rem" -gt 5 ] && timeout "$rem" python3 benchmarks/protocols.py --shapes $0 --sizes $1 --protocols $2 --seeds $3 --json "$out/protocols.jsonl" > "$out/log_$0_$1_$2_$3.txt" 2>&1 || echo "$0 $1 $2 $3" >> "$out/unfinished.txt"' < "$tasks"
python3 benchmarks/protocols.py --report "$out/protocols.jsonl" | tee "$out/protocols.txt"
