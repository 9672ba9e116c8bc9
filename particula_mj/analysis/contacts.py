"""Contact analysis: coordination numbers, rattlers, force statistics, fabric tensor.

Contacts come from ``pack.contacts`` (what the simulation recorded) or from
:func:`geometric_contacts` (geometry alone, for lattices and packs stored without
contacts). Grain-grain contacts are counted per *pair*: several contact points between the
same two grains (MuJoCo gives up to four for two meshes) are one contact.

Grains next to the boundaries have fewer grain-grain contacts for geometric reasons, so the
coordination statistics use only *interior* grains: active grains that touch neither a wall,
the floor nor the lid and that stay ``exclude_band`` mean diameters away
from the side walls, the floor and the top surface (:func:`~.porosity.top_surface`)
(measured from the grain's bounding box; for a cylinder from its largest distance from the
axis).
Rattlers are interior grains with fewer than ``rattler_threshold`` (4) contacts; the mean
coordination is reported with and without them.

References:
    Aste, T., Saadatfar, M., Senden, T. J. (2005). Geometrical structure of disordered
    sphere packings. Physical Review E 71, 061302.
    Oda, M. (1982). Fabric tensor for discontinuous geological materials. Soils and
    Foundations 22, 96-108.
    Mueth, D. M., Jaeger, H. M., Nagel, S. R. (1998). Force distribution in a granular
    medium. Physical Review E 57, 3164-3169.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from ..pack import CONTAINER_ID, LID_ID, Contacts
from .porosity import mean_diameter, top_surface
from .raster import PackSolids, pack_solids

DEFAULT_EXCLUDE_BAND = 1.0
"""Grains whose bounding sphere comes within this many mean diameters of a wall, the floor
or the top surface are left out of coordination statistics."""
RATTLER_THRESHOLD = 4


def _wall_contacts(pack, solids: PackSolids, tol: float) -> Contacts:
    """Grain-container and grain-lid contacts from each grain's extremes (exact for spheres
    and polytopes, sampled surfaces for curved primitives)."""
    rows, walls, normals, points, gaps = [], [], [], [], []
    lo, hi, c = solids.lower, solids.upper, solids.position

    def add(mask, gap, normal, point, wall=CONTAINER_ID):
        idx = np.flatnonzero(mask)
        rows.append(solids.index[idx])
        walls.append(np.full(len(idx), wall))
        normals.append(np.broadcast_to(normal, (len(idx), 3)) if np.ndim(normal) == 1 else normal[idx])
        points.append(point[idx])
        gaps.append(gap[idx])

    floor_gap = lo[:, 2]
    add(floor_gap <= tol, floor_gap, np.array([0, 0, -1.0]), np.column_stack([c[:, :2], lo[:, 2]]))
    size = pack.container.size
    if pack.container.kind == "cylinder":
        R = size[0] / 2
        gap = R - solids.rxy_max
        rho = np.maximum(np.hypot(c[:, 0], c[:, 1]), 1e-300)
        n = np.column_stack([c[:, 0] / rho, c[:, 1] / rho, np.zeros(len(c))])
        add(gap <= tol, gap, n, np.column_stack([n[:, :2] * R, c[:, 2]]))
    else:
        for k in (0, 1):
            for sign in (-1, 1):
                half = size[k] / 2
                gap = half - sign * (hi[:, k] if sign > 0 else lo[:, k])
                n = np.zeros(3)
                n[k] = sign
                p = c.copy()
                p[:, k] = sign * half
                add(gap <= tol, gap, n, p)
    if pack.lid is not None and np.isfinite(pack.lid.height):
        gap = pack.lid.height - hi[:, 2]
        add(gap <= tol, gap, np.array([0, 0, 1.0]), np.column_stack([c[:, :2], hi[:, 2]]), LID_ID)
    if not rows:
        return Contacts.empty()
    k = sum(len(r) for r in rows)
    pairs = np.column_stack([np.concatenate(rows), np.concatenate(walls)]).astype(int)
    nan = np.full(k, np.nan)
    return Contacts(pairs, np.concatenate(points).reshape(-1, 3), np.concatenate(normals).reshape(-1, 3),
                    nan, nan.copy(), np.concatenate(gaps))


def _mujoco_contacts_rows(pack, solids: PackSolids, rows: np.ndarray, tol: float):
    """MuJoCo contacts among the grains ``rows`` of ``solids``: (row pairs, points, normals, dist)."""
    import mujoco

    spec = mujoco.MjSpec()
    spec.option.gravity = [0, 0, 0]
    # arena for the broadphase (~2 n^2 bytes) and the contacts, as scene/builder sizes it
    spec.memory = max(64 << 20, len(rows) * (64 << 10))
    geom_row = []
    for g in rows:
        s = solids.shapes[solids.shape_id[g]]
        sc = float(solids.scale[g])
        grain = pack.shapes[pack.shape_id[solids.index[g]]]
        q = np.asarray(pack.quaternion[solids.index[g]], float)
        body = spec.worldbody.add_body(pos=solids.position[g].tolist(), quat=q.tolist())
        body.add_freejoint()
        kw = dict(margin=tol, gap=0.0, contype=1, conaffinity=1)
        if s.kind != "convex":
            gtype = getattr(mujoco.mjtGeom, f"mjGEOM_{s.kind.upper()}")
            size = [sc * v for v in s.size] + [0.0] * (3 - len(s.size))
            body.add_geom(type=gtype, size=size, **kw)
            geom_row.append(g)
            continue
        parts = [p.vertices for p in grain.parts] or [grain.vertices]
        for j, v in enumerate(parts):
            name = f"m{g}_{j}"
            spec.add_mesh(name=name, uservert=(sc * np.asarray(v, float)).ravel().tolist())
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, **kw)
            geom_row.append(g)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_collision(model, data)
    n = data.ncon
    row_of_geom = np.asarray(geom_row)
    con = data.contact
    g1, g2 = row_of_geom[np.asarray(con.geom1[:n], int)], row_of_geom[np.asarray(con.geom2[:n], int)]
    dist = np.asarray(con.dist[:n], float)
    keep = (dist <= tol) & (g1 != g2)
    return (np.column_stack([g1, g2])[keep], np.asarray(con.pos[:n], float)[keep],
            np.asarray(con.frame[:n, :3], float)[keep], dist[keep])


def _mujoco_grain_contacts(pack, solids: PackSolids, tol: float, chunk: int = 600) -> Contacts:
    """Grain-grain contacts of arbitrary shapes by MuJoCo's collision detection.

    MuJoCo's compile time grows with the square of the number of meshes (about 1 s for
    1000, 11 s for 4000 on a 2-core machine), so the grains are taken in slabs of
    ``chunk`` (sorted by height), each with the later slabs' grains that reach into it;
    every pair is found once, in the slab of its lower-ranked grain.
    """
    n = solids.n
    order = np.argsort(solids.lower[:, 2], kind="stable")
    chunks = np.array_split(order, max(1, math.ceil(n / chunk)))
    owner = np.empty(n, int)
    for k, c in enumerate(chunks):
        owner[c] = k
    out = []
    for k, core in enumerate(chunks):
        z0, z1 = solids.lower[core, 2].min() - tol, solids.upper[core, 2].max() + tol
        halo = np.flatnonzero((owner > k) & (solids.lower[:, 2] <= z1) & (solids.upper[:, 2] >= z0))
        pairs, pts, nrm, dist = _mujoco_contacts_rows(pack, solids, np.concatenate([core, halo]), tol)
        mine = (owner[pairs[:, 0]] == k) | (owner[pairs[:, 1]] == k)
        out.append((pairs[mine], pts[mine], nrm[mine], dist[mine]))
    pairs = np.vstack([o[0] for o in out])
    if not len(pairs):
        return Contacts.empty()
    k = len(pairs)
    return Contacts(solids.index[pairs].astype(int), np.vstack([o[1] for o in out]), np.vstack([o[2] for o in out]),
                    np.full(k, np.nan), np.full(k, np.nan), np.concatenate([o[3] for o in out]))


def geometric_contacts(pack, tolerance: float | None = None, walls: bool = True) -> Contacts:
    """Contacts from the grain geometry alone.

    Spheres (every grain an exact sphere): exact, pairs with centre distance
    ``<= r1 + r2 + tolerance`` (a cKDTree search). Any other shapes: MuJoCo's own collision
    detection (the same convex geoms it simulates: primitives and convex parts, geom margin
    = ``tolerance``) on models built from the pack in its final pose, in height slabs of
    600 grains (MuJoCo's compile is quadratic in the number of meshes); one grain pair may
    give several points. ~1.5 s per 1000 mesh grains on a 2-core machine. Wall, floor and lid contacts come from each grain's extreme points.

    The contacts carry no forces (``normal_force`` and ``tangential_force`` are NaN);
    ``distance`` is the gap (negative: overlap).

    Args:
        pack: the pack.
        tolerance: largest gap that still counts as a contact, m (default 1e-3 mean
            diameters; X-ray studies of bead packs use thresholds of a few percent, see
            Aste et al. 2005, and coordination numbers grow with it).
        walls: also return grain-wall contacts (pairs ``(i, CONTAINER_ID)`` / ``(i, LID_ID)``).

    Returns:
        :class:`~particula_mj.pack.Contacts` with normals from ``pairs[:, 0]`` to ``pairs[:, 1]``.
    """
    tol = 1e-3 * mean_diameter(pack) if tolerance is None else float(tolerance)
    if tol < 0:
        raise ValueError(f"tolerance = {tolerance!r}: must be >= 0 (m)")
    solids = pack_solids(pack)
    if solids.is_sphere.all():
        c, r = solids.position, solids.radius
        pairs = cKDTree(c).query_pairs(2 * r.max() + tol, output_type="ndarray")
        if len(pairs):
            i, j = pairs[:, 0], pairs[:, 1]
            v = c[j] - c[i]
            dist = np.linalg.norm(v, axis=1)
            gap = dist - r[i] - r[j]
            ok = gap <= tol
            i, j, v, dist, gap = i[ok], j[ok], v[ok], dist[ok], gap[ok]
            u = v / np.maximum(dist, 1e-300)[:, None]
            pts = c[i] + u * (r[i] + 0.5 * gap)[:, None]
            k = len(i)
            grains = Contacts(np.column_stack([solids.index[i], solids.index[j]]), pts, u,
                              np.full(k, np.nan), np.full(k, np.nan), gap)
        else:
            grains = Contacts.empty()
    else:
        grains = _mujoco_grain_contacts(pack, solids, tol)
    if not walls:
        return grains
    w = _wall_contacts(pack, solids, tol)
    return Contacts(*(np.concatenate([getattr(grains, f), getattr(w, f)]) for f in
                      ("pairs", "points", "normals", "normal_force", "tangential_force", "distance")))


def _unique_pairs(contacts: Contacts):
    """Grain-grain contacts merged per unordered pair.

    Returns:
        (pairs (m, 2) int sorted per row, normal (m, 3) force-or-count-weighted unit normal,
        summed normal force (m,), number of points (m,)).
    """
    gg = contacts.between_grains()
    if len(gg) == 0:
        return np.zeros((0, 2), int), np.zeros((0, 3)), np.zeros(0), np.zeros(0, int)
    p = np.sort(gg.pairs, axis=1)
    flip = gg.pairs[:, 0] != p[:, 0]
    n = np.where(flip[:, None], -gg.normals, gg.normals)
    uniq, inv = np.unique(p, axis=0, return_inverse=True)
    inv = inv.ravel()
    m = len(uniq)
    f = np.asarray(gg.normal_force, float)
    acc = np.zeros((m, 3))
    np.add.at(acc, inv, n)
    norm = np.linalg.norm(acc, axis=1, keepdims=True)
    normal = acc / np.where(norm > 0, norm, 1)
    force = np.bincount(inv, weights=np.nan_to_num(f, nan=0.0), minlength=m)
    if np.isnan(f).all():
        force[:] = np.nan
    return uniq, normal, force, np.bincount(inv, minlength=m)


def _filter(contacts: Contacts, max_gap: float | None, min_force: float | None) -> Contacts:
    keep = np.ones(len(contacts), bool)
    if max_gap is not None:
        keep &= np.asarray(contacts.distance) <= max_gap
    if min_force is not None:
        keep &= np.nan_to_num(np.asarray(contacts.normal_force, float), nan=np.inf) > min_force
    return Contacts(*(getattr(contacts, f)[keep] for f in
                      ("pairs", "points", "normals", "normal_force", "tangential_force", "distance")))


def interior_grains(pack, contacts: Contacts | None = None, exclude_band: float = DEFAULT_EXCLUDE_BAND,
                    top: float | None = None) -> np.ndarray:
    """(n,) bool: grains used for coordination statistics (module docstring).

    Args:
        pack: the pack.
        contacts: contacts (wall contacts exclude their grains); default ``pack.contacts``.
        exclude_band: distance from walls, floor and top surface, mean diameters.
        top: top-surface height, m (default :func:`~.porosity.top_surface`).
    """
    contacts = pack.contacts if contacts is None else contacts
    d = mean_diameter(pack)
    top = top_surface(pack) if top is None else top
    sol = pack_solids(pack)
    band = exclude_band * d
    ok = (sol.lower[:, 2] >= band) & (sol.upper[:, 2] <= top - band)
    size = pack.container.size
    if pack.container.kind == "cylinder":
        ok &= sol.rxy_max <= size[0] / 2 - band
    else:
        ok &= (sol.lower[:, 0] >= -size[0] / 2 + band) & (sol.upper[:, 0] <= size[0] / 2 - band)
        ok &= (sol.lower[:, 1] >= -size[1] / 2 + band) & (sol.upper[:, 1] <= size[1] / 2 - band)
    out = np.zeros(pack.n, bool)
    out[sol.index[ok]] = True
    if len(contacts):
        at_wall = np.asarray(contacts.pairs)
        wall_rows = (at_wall < 0).any(axis=1)
        out[at_wall[wall_rows].max(axis=1)] = False
    return out


def _contacts_or_geometric(pack, contacts: Contacts | None) -> tuple[Contacts, str]:
    """``contacts``, else the pack's, else (no grain-grain contact stored) geometric ones."""
    if contacts is not None:
        return contacts, "pack"
    if len(pack.contacts.between_grains()) == 0:
        return geometric_contacts(pack), "geometric"
    return pack.contacts, "pack"


def contact_counts(pack, contacts: Contacts | None = None) -> np.ndarray:
    """(n,) int: distinct grain neighbours of every grain (walls and lid not counted).

    ``contacts`` default: the pack's, or geometric contacts when it stores none."""
    contacts, _ = _contacts_or_geometric(pack, contacts)
    pairs, _, _, _ = _unique_pairs(contacts)
    return np.bincount(pairs.ravel(), minlength=pack.n)[:pack.n] if len(pairs) else np.zeros(pack.n, int)


def coordination(pack, contacts: Contacts | None = None, exclude_band: float = DEFAULT_EXCLUDE_BAND,
                 rattler_threshold: int = RATTLER_THRESHOLD, max_gap: float | None = None,
                 min_force: float | None = None, top: float | None = None) -> dict:
    """Coordination numbers of the interior grains.

    Args:
        pack: the pack.
        contacts: contacts to use (default ``pack.contacts``; when it has no grain-grain
            contacts, :func:`geometric_contacts` with its default tolerance).
        exclude_band: see :func:`interior_grains`, mean diameters.
        rattler_threshold: grains with fewer contacts are rattlers.
        max_gap: count only contacts with ``distance <= max_gap`` (m); None counts all.
        min_force: count only contacts with normal force above this (N); None counts all
            (contacts without a recorded force, NaN, always count).
        top: top-surface height, m.

    Returns:
        dict: 'mean' (all interior grains), 'mean_without_rattlers', 'std', 'n_grains'
        (interior), 'n_rattlers', 'rattler_fraction', 'distribution' ({'z': [...],
        'count': [...]}), 'source' ('pack' or 'geometric'), 'per_grain' (n,) list (all
        grains, -1 outside the interior).
    """
    contacts, source = _contacts_or_geometric(pack, contacts)
    contacts = _filter(contacts, max_gap, min_force)
    z = contact_counts(pack, contacts)
    inner = interior_grains(pack, contacts, exclude_band, top)
    zi = z[inner]
    ratt = zi < rattler_threshold
    counts = np.bincount(zi) if len(zi) else np.zeros(0, int)
    per = np.where(inner, z, -1)
    return {
        "mean": float(zi.mean()) if len(zi) else math.nan,
        "mean_without_rattlers": float(zi[~ratt].mean()) if (~ratt).any() else math.nan,
        "std": float(zi.std()) if len(zi) else math.nan,
        "n_grains": int(len(zi)),
        "n_rattlers": int(ratt.sum()),
        "rattler_fraction": float(ratt.mean()) if len(zi) else math.nan,
        "rattler_threshold": int(rattler_threshold),
        "exclude_band": float(exclude_band),
        "distribution": {"z": list(range(len(counts))), "count": counts.tolist()},
        "mean_all_grains": float(z[np.asarray(pack.active, bool)].mean()),
        "source": source,
        "per_grain": per.tolist(),
    }


def force_statistics(pack, contacts: Contacts | None = None, bins: int = 30, f_max: float = 5.0,
                     per_pair: bool = True) -> dict:
    """Distribution of grain-grain normal forces normalised by their mean.

    Args:
        pack: the pack.
        contacts: default ``pack.contacts``.
        bins: histogram bins on [0, f_max].
        f_max: upper edge of the histogram, in units of the mean force.
        per_pair: sum the forces of several contact points between the same two grains.

    Returns:
        dict: 'n', 'mean_force' (N), 'std' / 'median' / 'max' of f/<f>, 'fraction_above_mean'
        (the strong network's share of contacts), 'tail_exponent' beta of a fit
        P(f) ~ exp(-beta f/<f>) for f > <f> (Mueth et al. 1998 found ~1.5), 'pdf' with bin
        centres and probability densities. Returns {'n': 0} when no forces are recorded.
    """
    contacts = pack.contacts if contacts is None else contacts
    if per_pair:
        _, _, f, _ = _unique_pairs(contacts)
    else:
        f = np.asarray(contacts.between_grains().normal_force, float)
    f = f[np.isfinite(f) & (f > 0)]
    if len(f) == 0:
        return {"n": 0, "note": "no recorded grain-grain normal forces"}
    x = f / f.mean()
    hist, edges = np.histogram(x, bins=bins, range=(0, f_max), density=True)
    hist = hist * (np.count_nonzero(x <= f_max) / len(x))
    mid = 0.5 * (edges[:-1] + edges[1:])
    tail = (mid > 1) & (hist > 0)
    beta = float(-np.polyfit(mid[tail], np.log(hist[tail]), 1)[0]) if tail.sum() >= 3 else math.nan
    return {
        "n": int(len(x)),
        "mean_force": float(f.mean()),
        "std": float(x.std()),
        "median": float(np.median(x)),
        "max": float(x.max()),
        "fraction_above_mean": float((x > 1).mean()),
        "tail_exponent": beta,
        "pdf": {"f": mid.tolist(), "density": hist.tolist()},
    }


def fabric_tensor(pack, contacts: Contacts | None = None, grains: np.ndarray | None = None,
                  weight: str = "none") -> dict:
    """Fabric tensor F = <n (x) n> over grain-grain contacts (Oda 1982).

    Args:
        pack: the pack.
        contacts: default ``pack.contacts`` (or geometric contacts when it has none).
        grains: (n,) bool, use only contacts with at least one of these grains (e.g. the
            interior grains); default all.
        weight: 'none' (each contact pair once) or 'force' (weighted by normal force).

    Returns:
        dict: 'tensor' (3 x 3, trace 1), 'eigenvalues' (descending), 'eigenvectors'
        (columns), 'anisotropy' (lambda_1 - lambda_3; 0 isotropic), 'deviatoric_norm'
        sqrt(3/2 D:D) of D = F - I/3, 'vertical' F_zz (1/3 isotropic), 'n' pairs.
    """
    if contacts is None:
        contacts = pack.contacts
        if len(contacts.between_grains()) == 0:
            contacts = geometric_contacts(pack, walls=False)
    pairs, n, f, _ = _unique_pairs(contacts)
    if grains is not None and len(pairs):
        g = np.asarray(grains, bool)
        keep = g[pairs[:, 0]] | g[pairs[:, 1]]
        n, f = n[keep], f[keep]
    if len(n) == 0:
        return {"n": 0}
    if weight == "force":
        if not np.isfinite(f).any():
            raise ValueError("weight = 'force': the contacts carry no forces; use weight = 'none'")
        w = np.nan_to_num(f, nan=0.0)
    elif weight == "none":
        w = np.ones(len(n))
    else:
        raise ValueError(f"weight = {weight!r}: must be 'none' or 'force'")
    F = np.einsum("k,ki,kj->ij", w, n, n) / w.sum()
    val, vec = np.linalg.eigh(F)
    order = np.argsort(val)[::-1]
    val, vec = val[order], vec[:, order]
    D = F - np.eye(3) / 3
    return {
        "n": int(len(n)),
        "weight": weight,
        "tensor": F.tolist(),
        "eigenvalues": val.tolist(),
        "eigenvectors": vec.tolist(),
        "anisotropy": float(val[0] - val[2]),
        "deviatoric_norm": float(math.sqrt(1.5 * (D * D).sum())),
        "vertical": float(F[2, 2]),
    }


__all__ = ["DEFAULT_EXCLUDE_BAND", "RATTLER_THRESHOLD", "geometric_contacts", "interior_grains",
           "contact_counts", "coordination", "force_statistics", "fabric_tensor"]
