"""Benchmark: time and peak memory of voxelising packs of 1000 and 5000 grains.

Packs are built without simulation: a random sphere packing (overlap relaxation, solid
fraction 0.5), an FCC sphere lattice, and (when the grain factory is present) Perlin grains
(32 distinct shapes, amplitude 0.3, hull cap 32, random orientations) placed at the random
packing's sphere centres. Each is voxelised with labels (pore bool + int32 labels, 5 bytes a
voxel) at 10 and 20 voxels per mean diameter.

Time: median of ``--repeats`` runs of :func:`particula_mj.io.voxels.voxelize`. Peak memory:
tracemalloc's peak during one more run (numpy allocations are traced), next to the output
arrays' size. Prints a Markdown table.

    python benchmarks/voxelize.py [--sizes 1000 5000] [--vpd 10 20] [--repeats 3]
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import statistics
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from particula_mj.analysis import lattice_pack, random_sphere_pack  # noqa: E402
from particula_mj.io.voxels import voxelize  # noqa: E402


def fcc_cells(n: int) -> int:
    """Cells per edge of the FCC lattice pack whose sphere count is closest to ``n``."""
    return min(range(1, 25), key=lambda k: abs(lattice_pack("fcc", k).n - n))


def perlin_pack(base, n_shapes: int = 32):
    """Perlin grains at the sphere centres of ``base``, randomly oriented."""
    from scipy.spatial.transform import Rotation

    from particula_mj.grains.shapes import make_grain
    from particula_mj.spec import GrainShape

    shape = GrainShape(kind="perlin", amplitude=0.3, frequency=1.0, max_hull_vertices=32)
    shapes = tuple(make_grain(shape, 1.0, seed=k) for k in range(n_shapes))
    n = base.n
    rng = np.random.default_rng(0)
    q = Rotation.random(n, random_state=1).as_quat()[:, [3, 0, 1, 2]]
    return dataclasses.replace(base, shapes=shapes, shape_id=rng.integers(0, n_shapes, n), quaternion=q)


def packs(sizes):
    for n in sizes:
        rnd = random_sphere_pack(n, seed=0)
        yield "spheres, random", rnd
        yield "spheres, FCC lattice", lattice_pack("fcc", fcc_cells(n))
        try:
            yield "Perlin grains", perlin_pack(rnd)
        except ImportError:
            pass


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 5000])
    ap.add_argument("--vpd", type=float, nargs="+", default=[10.0, 20.0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"Python {platform.python_version()}, numpy {np.__version__}")
    print()
    print("| grains | pack | voxels/d | grid (voxels) | time s (median) | peak MiB (tracemalloc) | output MiB |")
    print("|---:|---|---:|---|---:|---:|---:|")
    for name, pack in packs(args.sizes):
        for vpd in args.vpd:
            times = []
            for _ in range(args.repeats):
                t = time.perf_counter()
                im = voxelize(pack, vpd, labels=True, max_bytes=8 * 2**30)
                times.append(time.perf_counter() - t)
                out = im.pore.nbytes + im.labels.nbytes
                shape = im.shape
                del im
            tracemalloc.start()
            im = voxelize(pack, vpd, labels=True, max_bytes=8 * 2**30)
            _, peak = tracemalloc.get_traced_memory()
            tracemalloc.stop()
            del im
            nx, ny, nz = shape
            print(f"| {pack.n} | {name} | {vpd:g} | {nx}x{ny}x{nz} = {nx * ny * nz / 1e6:.1f} M | "
                  f"{statistics.median(times):.2f} | {peak / 2**20:.0f} | {out / 2**20:.0f} |", flush=True)


if __name__ == "__main__":
    main()
