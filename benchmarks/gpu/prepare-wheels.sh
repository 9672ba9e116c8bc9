#!/bin/bash
# Run on your own machine, in the project's root. Downloads the Python 3.12 wheels that the GPU
# machine lacks (MuJoCo, MJX, MuJoCo Warp, Warp) and packs them into git-ignored folders .gpu1,
# .gpu2, .gpu3, each under the 64 MiB a device call can carry, each with a copy of install.sh.
# Then, on the device, three calls in a row (each within ~30 s of the last, so the machine stays warm):
#   carry [".gpu1"]  command: bash .gpu1/install.sh
#   carry [".gpu2"]  command: bash .gpu2/install.sh
#   carry [".gpu3"]  command: bash .gpu3/install.sh     -> prints "gpu wheels ready in /tmp/site"
# and every later call on that warm machine starts with: export PYTHONPATH=/tmp/site;
# Extra wheels: list them as arguments (NAME==VERSION).
# particula_mj copy: warp-lang pinned to 1.18.0, the version mujoco-mjx 3.17 names in its
# "warp" extra (MJX 3.17 carries its own MuJoCo Warp under mujoco.mjx.third_party and calls
# warp through its JAX FFI); mujoco-warp 4.0.0 (needs warp-lang >= 1.15) comes along for
# direct use of the mujoco_warp API; tomli-w (pure Python) lets the whole package import there
# (benchmarks/gpu/dense_study.py builds specs and packs on the device host).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(git rev-parse --show-toplevel)
cd "$root"
# the repository's exclude file (shared by every worktree: .git may be a file in a worktree)
exclude="$(git rev-parse --git-common-dir)/info/exclude"
mkdir -p "$(dirname "$exclude")"
for d in .gpu1 .gpu2 .gpu3 .gpu-dl; do grep -qx "/$d/" "$exclude" 2>/dev/null || echo "/$d/" >> "$exclude"; done
rm -rf .gpu1 .gpu2 .gpu3 .gpu-dl; mkdir -p .gpu1 .gpu2 .gpu3 .gpu-dl
python3 -m pip download -q --no-deps --only-binary=:all: --python-version 3.12 --implementation cp \
  --platform manylinux_2_28_x86_64 --platform manylinux_2_27_x86_64 --platform manylinux_2_17_x86_64 \
  --platform manylinux2014_x86_64 --platform manylinux1_x86_64 -d .gpu-dl \
  mujoco-core==4.0.1 mujoco-mjx==3.17.0 mujoco-warp==4.0.0 warp-lang==1.18.0 trimesh etils absl-py tomli-w "$@"
# one tarball of all wheels, split into three parts
tar -C .gpu-dl -cf .gpu-dl/all.tar $(cd .gpu-dl && ls *.whl)
split -n 3 -d .gpu-dl/all.tar .gpu-dl/part
mv .gpu-dl/part00 .gpu1/; mv .gpu-dl/part01 .gpu2/; mv .gpu-dl/part02 .gpu3/
for d in .gpu1 .gpu2 .gpu3; do cp "$here/install.sh" $d/; done
rm -rf .gpu-dl
du -sh .gpu1 .gpu2 .gpu3
