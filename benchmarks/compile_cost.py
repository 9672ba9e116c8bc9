"""What MuJoCo's compile costs against the number of bodies and their joints (issue 16).

N bodies, one 4 mm sphere each, on a grid, with no joint, one slide joint, a ball joint or a
free joint (as grains have), with and without names; CPU s of ``MjSpec.compile`` (median of
``--repeats``). A compile's cost grows with bodies x degrees of freedom where the bodies have
several dofs: see benchmarks/RESULTS.md, "Why 5000 spheres and HelloWorld miss".

    python benchmarks/compile_cost.py --sizes 1000 2000 4000
"""

from __future__ import annotations

import argparse
import statistics
import time

import mujoco

JOINTS = ("none", "slide", "ball", "free")


def scene(n: int, joint: str, named: bool) -> mujoco.MjSpec:
    s = mujoco.MjSpec()
    for i in range(n):
        b = s.worldbody.add_body(pos=[(i % 30) * 0.01, ((i // 30) % 30) * 0.01, (i // 900) * 0.01])
        if named:
            b.name = f"grain{i}"
        if joint == "free":
            b.add_freejoint()
        elif joint == "ball":
            b.add_joint(type=mujoco.mjtJoint.mjJNT_BALL)
        elif joint == "slide":
            b.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
        b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.004, 0, 0])
    return s


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000, 4000])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    print(f"mujoco {mujoco.__version__}")
    print(f"{'joint':>6} {'names':>5} {'N':>5} {'nv':>6} {'compile CPU s':>13}")
    for joint in JOINTS:
        for named in ((True, False) if joint == "free" else (True,)):
            for n in args.sizes:
                s = scene(n, joint, named)
                times = []
                for _ in range(args.repeats):
                    t = time.process_time()
                    m = s.compile()
                    times.append(time.process_time() - t)
                print(f"{joint:>6} {'yes' if named else 'no':>5} {n:5d} {m.nv:6d} {statistics.median(times):13.3f}", flush=True)


if __name__ == "__main__":
    main()
