"""Write assets/shell.obj: a thick spherical-cap shell (a bowl), the non-convex example mesh.

The solid is the region between two concentric spheres (outer radius 1, inner radius
``INNER``) within the polar angle ``THETA_MAX`` of +z, closed by a conical rim. It is built
as a surface of revolution of a closed profile, so it is watertight by construction.

Run once from the repository root: ``python tools/make_shell.py``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

OUTER, INNER = 1.0, 0.6
THETA_MAX = math.radians(100.0)
ARC_SEGMENTS = 14       # profile segments per spherical arc
AROUND = 28             # vertices per ring


def profile() -> np.ndarray:
    """Closed profile (rho, z) from the outer pole down the outer arc, across the rim, and up
    the inner arc to the inner pole. (K, 2) float; first and last points on the axis."""
    t = np.linspace(0.0, THETA_MAX, ARC_SEGMENTS + 1)
    outer = np.stack([OUTER * np.sin(t), OUTER * np.cos(t)], 1)
    inner = np.stack([INNER * np.sin(t[::-1]), INNER * np.cos(t[::-1])], 1)
    return np.vstack([outer, inner])


def revolve(prof: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Surface of revolution about z of a profile whose end points lie on the axis."""
    phi = 2.0 * math.pi * np.arange(n) / n
    rings = prof[1:-1]
    verts = [np.array([[0.0, 0.0, prof[0, 1]]])]
    for rho, z in rings:
        verts.append(np.stack([rho * np.cos(phi), rho * np.sin(phi), np.full(n, z)], 1))
    verts.append(np.array([[0.0, 0.0, prof[-1, 1]]]))
    v = np.vstack(verts)
    last = len(v) - 1
    i = np.arange(n)
    j = (i + 1) % n
    faces = [np.stack([np.zeros(n, int), 1 + i, 1 + j], 1)]
    for k in range(len(rings) - 1):
        a, b = 1 + k * n, 1 + (k + 1) * n
        faces.append(np.stack([a + i, b + i, b + j], 1))
        faces.append(np.stack([a + i, b + j, a + j], 1))
    a = 1 + (len(rings) - 1) * n
    faces.append(np.stack([np.full(n, last), a + j, a + i], 1))
    return v, np.vstack(faces)


def main() -> None:
    v, f = revolve(profile(), AROUND)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    if np.einsum("ij,ij->i", a, np.cross(b, c)).sum() < 0:
        f = f[:, ::-1]
    out = Path(__file__).resolve().parents[1] / "assets" / "shell.obj"
    lines = ["# particula_mj example: thick spherical-cap shell (bowl), non-convex; tools/make_shell.py",
             f"# outer radius {OUTER}, inner radius {INNER}, cap half-angle {math.degrees(THETA_MAX):.0f} deg"]
    lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in v]
    lines += [f"f {i + 1} {j + 1} {k + 1}" for i, j, k in f]
    out.write_text("\n".join(lines) + "\n")
    print(f"{out}: {len(v)} vertices, {len(f)} faces, {out.stat().st_size / 1024:.0f} KB")


if __name__ == "__main__":
    main()
