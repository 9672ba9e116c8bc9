"""HDF5, the main pack format.

Layout (format ``particula_mj.pack``, schema version 1.1)::

    /                 attrs: format, format_version (major schema version), schema_version
                             ("MAJOR.MINOR"), spec_toml, model_xml, provenance (JSON),
                             seed, particula_mj_version, mujoco_version
    /grains/          one dataset per per-grain column, shape (n,) or (n, k):
                      id, layer, group, shape_id, scale [m], position [m], quaternion (w,x,y,z),
                      volume [m^3], area [m^2], sphericity, equivalent_diameter [m], mass [kg],
                      density [kg/m^3], active, cemented, principal_axes [m] (n,3), inertia
                      [kg m^2] (n,3,3); attrs group_names (JSON). Every dataset carries its
                      units, frame, quaternion order and the geometry it describes as
                      attributes (DATASET_ATTRS): the per-grain measures are of the collided
                      solid, the solid MuJoCo simulated
    /shapes/<k>/      unit shape k (target diameter 1 m): vertices, faces (full resolution) and
                      parts/<j>/vertices, faces (convex collision parts, grain frame);
                      attrs kind, primitive (JSON), params (JSON).
                      Grain i's parts in its own frame are scale[i] x shapes/<shape_id[i]>/parts.
    /contacts/        pairs (k,2; -1 container, -2 lid), points, normals, normal_force [N],
                      tangential_force [N], distance [m]
    /container        attrs kind, size [m], wall_thickness [m], friction
    /lid              attrs height [m], force [N], target_force [N], area [m^2] (when present)
    /analysis         attrs results (JSON) when analysis results were stored

The file is written to a temporary file beside ``path`` and renamed when complete
(:mod:`._atomic`), so an interrupted write never leaves a file that looks complete.

Compatibility: a minor schema version only adds datasets or attributes, so this reader opens
every 1.x file (1.0 files have no ``schema_version``); a file of a newer major version is
refused with a message saying to upgrade. The history of versions is in CHANGELOG.md.
"""

from __future__ import annotations

import json
from pathlib import Path
from types import MappingProxyType

import h5py
import numpy as np

from ..grains.grain import ConvexPart, Grain
from ..pack import Contacts, ContainerGeometry, LidState, Pack
from ..spec import SpecError, loads
from ._atomic import atomic_path

FORMAT = "particula_mj.pack"
FORMAT_VERSION = 1
"""Major schema version (attribute ``format_version``): a reader refuses a file whose major
version is newer than its own, since a new major version may rename or remove datasets."""
SCHEMA_VERSION = "1.1"
"""Full schema version ``MAJOR.MINOR`` (attribute ``schema_version``, from 1.1 on). A minor
version only adds datasets or attributes, so any 1.x reader reads any 1.y file; files
without the attribute are 1.0."""
GRAIN_COLUMNS = ("layer", "group", "shape_id", "scale", "position", "quaternion", "volume", "area",
                 "sphericity", "equivalent_diameter", "mass", "density", "active", "cemented")
CONTACT_COLUMNS = ("pairs", "points", "normals", "normal_force", "tangential_force", "distance")
OPTIONAL_GRAIN_COLUMNS = ("principal_axes", "inertia")
"""Per-grain columns written when the pack has them (packs built by a simulation do)."""
COLLIDED = "collided solid: the geometry MuJoCo simulated (exact primitive, or union of the convex parts)"
SURFACE = "full-resolution surface mesh (not simulated; scaled like the collided solid)"
DATASET_ATTRS = {
    "grains/scale": {"units": "m", "meaning": "target diameter in the sizing mode; unit shape x scale = the grain"},
    "grains/position": {"units": "m", "frame": "world", "meaning": "centroid of the collided solid"},
    "grains/quaternion": {"units": "1", "order": "w x y z", "frame": "grain frame to world"},
    "grains/volume": {"units": "m^3", "geometry": COLLIDED},
    "grains/area": {"units": "m^2", "geometry": COLLIDED},
    "grains/sphericity": {"units": "1", "geometry": COLLIDED},
    "grains/equivalent_diameter": {"units": "m", "geometry": COLLIDED},
    "grains/mass": {"units": "kg", "geometry": COLLIDED},
    "grains/density": {"units": "kg/m^3"},
    "grains/principal_axes": {"units": "m", "geometry": COLLIDED, "meaning": "equal-inertia ellipsoid axes"},
    "grains/inertia": {"units": "kg m^2", "geometry": COLLIDED, "frame": "grain frame, about the centroid"},
    "contacts/points": {"units": "m", "frame": "world"},
    "contacts/normals": {"units": "1", "frame": "world"},
    "contacts/normal_force": {"units": "N"},
    "contacts/tangential_force": {"units": "N"},
    "contacts/distance": {"units": "m", "meaning": "signed gap of the collided solids (negative: penetration)"},
}
"""Attributes of the datasets: units, frames, the quaternion order, which geometry."""


class NotAPackError(ValueError):
    """The file exists but is not a particula_mj pack."""


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, MappingProxyType):
        return dict(o)
    return str(o)


def to_json(obj) -> str:
    return json.dumps(obj, default=_json_default)


def save_pack(pack: Pack, path: str | Path) -> Path:
    """Write ``pack`` to ``path`` (atomically). Returns the path."""
    path = Path(path)
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w") as f:
            f.attrs["format"] = FORMAT
            f.attrs["format_version"] = FORMAT_VERSION
            f.attrs["schema_version"] = SCHEMA_VERSION
            f.attrs["spec_toml"] = pack.provenance.get("spec_toml") or _spec_toml(pack)
            f.attrs["model_xml"] = pack.model_xml
            f.attrs["provenance"] = to_json({k: v for k, v in pack.provenance.items() if k != "spec_toml"})
            f.attrs["seed"] = pack.spec.seed
            f.attrs["particula_mj_version"] = str(pack.provenance.get("particula_mj", ""))
            f.attrs["mujoco_version"] = str(pack.provenance.get("mujoco", ""))
            g = f.create_group("grains")
            g.create_dataset("id", data=np.arange(pack.n))
            for name in GRAIN_COLUMNS:
                g.create_dataset(name, data=np.asarray(getattr(pack, name)), compression="gzip")
            for name in OPTIONAL_GRAIN_COLUMNS:
                if getattr(pack, name) is not None:
                    g.create_dataset(name, data=np.asarray(getattr(pack, name)), compression="gzip")
            g.attrs["group_names"] = json.dumps(list(pack.group_names))
            s = f.create_group("shapes")
            for k, shape in enumerate(pack.shapes):
                sk = s.create_group(str(k))
                sk.create_dataset("vertices", data=shape.vertices).attrs.update(units="m (unit shape)", geometry=SURFACE)
                sk.create_dataset("faces", data=shape.faces).attrs["geometry"] = SURFACE
                sk.attrs["kind"] = shape.kind
                sk.attrs["primitive"] = to_json(shape.primitive)
                sk.attrs["params"] = to_json(dict(shape.params))
                parts = sk.create_group("parts")
                parts.attrs["geometry"] = ("convex parts MuJoCo collides (MuJoCo builds their hull from the vertices)"
                                           if shape.primitive is None else
                                           "not simulated: the primitive (attribute 'primitive') is")
                for j, part in enumerate(shape.parts):
                    pj = parts.create_group(str(j))
                    pj.create_dataset("vertices", data=part.vertices)
                    pj.create_dataset("faces", data=part.faces)
            c = f.create_group("contacts")
            for name in CONTACT_COLUMNS:
                c.create_dataset(name, data=getattr(pack.contacts, name), compression="gzip")
            cont = f.create_group("container")
            for name in ("kind", "size", "wall_thickness", "friction"):
                cont.attrs[name] = getattr(pack.container, name)
            if pack.lid is not None:
                lid = f.create_group("lid")
                for name in ("height", "force", "target_force", "area"):
                    lid.attrs[name] = getattr(pack.lid, name)
            if pack.analysis:
                f.create_group("analysis").attrs["results"] = to_json(pack.analysis)
            for name, attrs in DATASET_ATTRS.items():
                if name in f:
                    f[name].attrs.update(attrs)
    return path


def _spec_toml(pack: Pack) -> str:
    from ..spec import dumps

    return dumps(pack.spec)


def store_analysis(path: str | Path, results: dict) -> None:
    """Add (or replace) analysis results in an existing pack file."""
    with atomic_path(path, keep=True) as tmp, h5py.File(tmp, "a") as f:
        if "analysis" in f:
            del f["analysis"]
        f.create_group("analysis").attrs["results"] = to_json(results)


def _check(path: Path) -> None:
    if not path.is_file():
        raise FileNotFoundError(f"pack file {str(path)!r} not found")
    if not h5py.is_hdf5(path):
        raise NotAPackError(f"{str(path)!r} is not an HDF5 file, so not a particula_mj pack")


def _check_version(path: Path, attrs) -> None:
    """NotAPackError if the file's schema is newer (major version) than this reader's."""
    major = attrs.get("format_version", FORMAT_VERSION)
    full = attrs.get("schema_version", f"{major}.0")
    if isinstance(full, bytes):
        full = full.decode()
    if int(major) > FORMAT_VERSION:
        raise NotAPackError(f"{str(path)!r} is a pack of schema version {full}, newer than this particula_mj "
                            f"reads ({FORMAT_VERSION}.x, up to {SCHEMA_VERSION}); upgrade particula_mj to open it")


def load_pack(path: str | Path) -> Pack:
    """Read a pack written by :func:`save_pack`.

    Raises:
        FileNotFoundError: no such file.
        NotAPackError: not HDF5, HDF5 without the pack format marker, a newer major schema
            version, or a pack whose datasets are missing or unreadable (a truncated file).
    """
    path = Path(path)
    _check(path)
    try:
        return _read_pack(path)
    except SpecError as exc:
        raise NotAPackError(f"{str(path)!r}: the spec stored in the pack is not valid for this particula_mj: {exc}") from None
    except (KeyError, OSError, ValueError, TypeError) as exc:
        if isinstance(exc, (NotAPackError, FileNotFoundError)):
            raise
        what = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        raise NotAPackError(f"{str(path)!r} is not a complete particula_mj pack (truncated or damaged?): "
                            f"{' '.join(str(what).split())}") from None


def _read_pack(path: Path) -> Pack:
    with h5py.File(path, "r") as f:
        if f.attrs.get("format") != FORMAT:
            raise NotAPackError(f"{str(path)!r} is an HDF5 file but not a particula_mj pack (no '{FORMAT}' format attribute)")
        _check_version(path, f.attrs)
        spec = loads(f.attrs["spec_toml"])
        g = f["grains"]
        cols = {name: g[name][()] for name in GRAIN_COLUMNS}
        cols.update({name: g[name][()] for name in OPTIONAL_GRAIN_COLUMNS if name in g})
        shapes = []
        for k in range(len(f["shapes"])):
            sk = f["shapes"][str(k)]
            parts = tuple(ConvexPart(sk["parts"][str(j)]["vertices"][()], sk["parts"][str(j)]["faces"][()])
                          for j in range(len(sk["parts"])))
            prim = json.loads(sk.attrs["primitive"])
            prim = None if prim is None else (prim[0], tuple(prim[1]))
            shapes.append(Grain(str(sk.attrs["kind"]), sk["vertices"][()], sk["faces"][()], parts, prim,
                                MappingProxyType(json.loads(sk.attrs["params"]))))
        contacts = Contacts(*(f["contacts"][name][()] for name in CONTACT_COLUMNS))
        ca = f["container"].attrs
        container = ContainerGeometry(str(ca["kind"]), tuple(float(x) for x in ca["size"]),
                                      float(ca["wall_thickness"]), float(ca["friction"]))
        lid = None
        if "lid" in f:
            la = f["lid"].attrs
            lid = LidState(float(la["height"]), float(la["force"]), float(la["target_force"]), float(la["area"]))
        prov = json.loads(f.attrs["provenance"])
        prov["spec_toml"] = str(f.attrs["spec_toml"])
        analysis = json.loads(f["analysis"].attrs["results"]) if "analysis" in f else {}
        return Pack(spec=spec, shapes=tuple(shapes), group_names=tuple(json.loads(g.attrs["group_names"])),
                    contacts=contacts, container=container, lid=lid, model_xml=str(f.attrs["model_xml"]),
                    provenance=prov, analysis=analysis, **cols)
