"""PackSpec: the full description of a pack, as frozen dataclasses with TOML load/dump.

Everything a run needs flows from one :class:`PackSpec`. Each dataclass validates itself
when constructed and raises :class:`SpecError` naming the field, the bad value and what is
allowed; :func:`from_dict` adds the path of the field inside the spec
(``layers[0].groups[1].shape.amplitude``).

Units are SI throughout: metres, kilograms, seconds, pascals.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any, get_args, get_origin, get_type_hints

import tomli_w

from .errors import SpecError


from .spec_checks import (SEED_MAX, _choice, _is_number, _nonnegative, _positive,  # noqa: F401
                          _positive_triple, _require, _seed)

SHAPE_KINDS = ("sphere", "ellipsoid", "box", "cylinder", "perlin", "deformed_cube", "mesh")
SIZING_MODES = ("volume", "inside_sphere", "contains_sphere")
DISTRIBUTION_KINDS = ("constant", "uniform", "normal", "lognormal", "phi", "table")
GRADINGS = ("random", "fining_upward", "coarsening_upward")
CONTAINER_KINDS = ("box", "cylinder")
SOLVERS = ("Newton", "CG", "PGS")
CONES = ("pyramidal", "elliptic")
PROTOCOLS = ("loose", "dense", "compacted")
PRESETS = ("fast", "balanced", "accurate")
SHAKE_WHEN = ("none", "during", "after", "both")
MAX_THREADS = 256
"""Largest solver.threads accepted."""
LID_MODES = ("pressure", "height")


@dataclass(frozen=True)
class GrainShape:
    """How one grain looks, before sizing.

    Attributes:
        kind: one of SHAPE_KINDS.
        amplitude: Perlin displacement amplitude, relative to the radius (perlin,
            deformed_cube); 0 gives the undeformed icosphere or cube.
        frequency: Perlin base frequency (cycles per unit radius).
        octaves: number of fBm octaves.
        lacunarity: frequency multiplier per octave.
        persistence: amplitude multiplier per octave.
        subdivisions: icosphere subdivision level (perlin, sphere mesh).
        aspect_ratio: ellipsoid c/a with a = b (0.2 disks ... 5 needles); ignored when
            ``semi_axes`` is given.
        semi_axes: ellipsoid semi-axis ratios (a, b, c); scaled by ``sizing``.
        box_ratios: box side ratios (x, y, z).
        height_ratio: cylinder height / diameter.
        mesh_path: STL/OBJ/PLY file for kind 'mesh' (relative to the spec file).
        sizing: 'volume' (equal volume with the sphere of the target diameter),
            'inside_sphere' (grain inscribed in that sphere), 'contains_sphere' (that sphere
            inscribed in the grain).
        max_hull_vertices: cap on each convex part's vertices for simulation.
        unique_shapes: distinct random shapes drawn per group (0: one per grain); grains
            reuse them with their own size and orientation.
    """

    kind: str = "sphere"
    amplitude: float = 0.0
    frequency: float = 1.0
    octaves: int = 3
    lacunarity: float = 2.0
    persistence: float = 0.5
    subdivisions: int = 3
    aspect_ratio: float = 1.0
    semi_axes: tuple[float, float, float] | None = None
    box_ratios: tuple[float, float, float] = (1.0, 1.0, 1.0)
    height_ratio: float = 1.0
    mesh_path: str | None = None
    sizing: str = "volume"
    max_hull_vertices: int = 32
    unique_shapes: int = 32

    def __post_init__(self):
        _choice("kind", self.kind, SHAPE_KINDS)
        _nonnegative("amplitude", self.amplitude)
        _positive("frequency", self.frequency)
        _require("octaves", self.octaves, isinstance(self.octaves, int) and 1 <= self.octaves <= 12,
                 "must be an integer in [1, 12]")
        _positive("lacunarity", self.lacunarity)
        _positive("persistence", self.persistence)
        _require("subdivisions", self.subdivisions,
                 isinstance(self.subdivisions, int) and 0 <= self.subdivisions <= 6,
                 "must be an integer in [0, 6]")
        _positive("aspect_ratio", self.aspect_ratio)
        if self.semi_axes is not None:
            _positive_triple("semi_axes", self.semi_axes)
        _positive_triple("box_ratios", self.box_ratios)
        _positive("height_ratio", self.height_ratio)
        if self.kind == "mesh":
            _require("mesh_path", self.mesh_path, bool(self.mesh_path), "a mesh file path is required for kind 'mesh'")
        _choice("sizing", self.sizing, SIZING_MODES)
        _require("max_hull_vertices", self.max_hull_vertices,
                 isinstance(self.max_hull_vertices, int) and 4 <= self.max_hull_vertices <= 1024,
                 "must be an integer in [4, 1024]")
        _require("unique_shapes", self.unique_shapes,
                 isinstance(self.unique_shapes, int) and self.unique_shapes >= 0, "must be an integer >= 0")


@dataclass(frozen=True)
class SizeDistribution:
    """Distribution of the grains' target diameters (metres).

    Attributes:
        kind: 'constant' (``diameter``), 'uniform' (``low``..``high``), 'normal' (``mean``,
            ``std``; truncated at > 0), 'lognormal' (``mean``, ``std`` of the diameter
            itself), 'phi' (Krumbein phi normal with ``phi_mean``, ``phi_std``;
            D = 1 mm x 2^-phi), 'table' (``path`` to a Particula ``size,weight`` PDF file;
            D = size x ``multiplier`` + ``offset``).
        min_diameter, max_diameter: optional truncation (resampling), metres.
    """

    kind: str = "constant"
    diameter: float = 0.01
    low: float = 0.008
    high: float = 0.012
    mean: float = 0.01
    std: float = 0.002
    phi_mean: float = 1.0
    phi_std: float = 0.5
    path: str | None = None
    multiplier: float = 1.0
    offset: float = 0.0
    min_diameter: float | None = None
    max_diameter: float | None = None

    def __post_init__(self):
        _choice("kind", self.kind, DISTRIBUTION_KINDS)
        _positive("diameter", self.diameter)
        if self.kind == "uniform":
            _positive("low", self.low)
            _require("high", self.high, isinstance(self.high, (int, float)) and self.high > self.low,
                     f"must be > low ({self.low})")
        if self.kind in ("normal", "lognormal"):
            _positive("mean", self.mean)
            _nonnegative("std", self.std)
        if self.kind == "phi":
            _require("phi_mean", self.phi_mean, isinstance(self.phi_mean, (int, float)) and math.isfinite(self.phi_mean),
                     "must be a finite number")
            _nonnegative("phi_std", self.phi_std)
        if self.kind == "table":
            _require("path", self.path, bool(self.path), "a size-PDF file path is required for kind 'table'")
            _positive("multiplier", self.multiplier)
            _require("offset", self.offset, isinstance(self.offset, (int, float)) and math.isfinite(self.offset),
                     "must be a finite number")
        _positive("min_diameter", self.min_diameter, allow_none=True)
        _positive("max_diameter", self.max_diameter, allow_none=True)
        if self.min_diameter is not None and self.max_diameter is not None:
            _require("max_diameter", self.max_diameter, self.max_diameter > self.min_diameter,
                     f"must be > min_diameter ({self.min_diameter})")


@dataclass(frozen=True)
class GrainGroup:
    """A family of grains within a layer.

    Attributes:
        name: label used in outputs.
        shape: the grain shape.
        size: the target-diameter distribution.
        proportion: share of the layer (by number or volume, see PackSpec).
        density: kg/m^3.
        friction: sliding friction coefficient (0 gives frictionless contacts, condim 1).
        restitution: coefficient of restitution in [0, 1), mapped to the contact damping ratio.
        grading: 'random', 'fining_upward' (large grains first), 'coarsening_upward'.
    """

    name: str = "grains"
    shape: GrainShape = field(default_factory=GrainShape)
    size: SizeDistribution = field(default_factory=SizeDistribution)
    proportion: float = 1.0
    density: float = 2650.0
    friction: float = 0.5
    restitution: float = 0.1
    grading: str = "random"

    def __post_init__(self):
        _positive("proportion", self.proportion)
        _positive("density", self.density)
        _nonnegative("friction", self.friction)
        _require("restitution", self.restitution,
                 isinstance(self.restitution, (int, float)) and 0 <= self.restitution < 1, "must be in [0, 1)")
        _choice("grading", self.grading, GRADINGS)


@dataclass(frozen=True)
class Layer:
    """A bed deposited in order.

    Attributes:
        name: label used in outputs.
        proportion: share of the pack's grain count (or volume).
        groups: grain groups of this layer.
        rest_time: simulated seconds to keep settling after the last grain is released.
        cement: after deposition the layer's grains become static geoms.
        disappear: after deposition the layer's grains are removed from the simulation
            (kept in the output).
        shake: 'none', 'during' deposition, 'after' it, or 'both' (uses PackSpec.shaking).
    """

    name: str = "layer"
    proportion: float = 1.0
    groups: tuple[GrainGroup, ...] = (GrainGroup(),)
    rest_time: float = 0.5
    cement: bool = False
    disappear: bool = False
    shake: str = "none"

    def __post_init__(self):
        _positive("proportion", self.proportion)
        _require("groups", self.groups, len(self.groups) >= 1, "a layer needs at least one grain group")
        _nonnegative("rest_time", self.rest_time)
        _require("cement", self.cement, isinstance(self.cement, bool), "must be true or false")
        _require("disappear", self.disappear, isinstance(self.disappear, bool), "must be true or false")
        _require("cement", self.cement, not (self.cement and self.disappear),
                 "a layer cannot both cement and disappear")
        _choice("shake", self.shake, SHAKE_WHEN)


@dataclass(frozen=True)
class Container:
    """The vessel grains are poured into (inner dimensions, metres).

    Attributes:
        kind: 'box' or 'cylinder'.
        size: inner (x, y, z); for a cylinder x is the diameter (y is ignored).
        auto_size: scale ``size`` (keeping its proportions) so that the pack's expected bulk
            volume, total grain volume / (1 - estimated_porosity), fills the container up to
            (1 - buffer) of its height, as Particula's "Modify Scale Automatically".
        estimated_porosity: porosity used by auto sizing.
        buffer: fraction of the height left above the expected pack (head room; not Particula's
            Buffer Length, which narrows the release area).
        friction: wall friction coefficient.
        open_top: no lid unless PackSpec.lid asks for one; False forbids a lid.
    """

    kind: str = "box"
    size: tuple[float, float, float] = (0.1, 0.1, 0.2)
    auto_size: bool = True
    estimated_porosity: float = 0.45
    buffer: float = 0.3
    friction: float = 0.5
    open_top: bool = True

    def __post_init__(self):
        _choice("kind", self.kind, CONTAINER_KINDS)
        _require("size", self.size, isinstance(self.size, (tuple, list)) and len(self.size) == 3 and all(
            _is_number(s) and s > 0 for s in self.size), "must be three finite numbers > 0 (metres)")
        _require("estimated_porosity", self.estimated_porosity,
                 isinstance(self.estimated_porosity, (int, float)) and 0 <= self.estimated_porosity < 1,
                 "must be in [0, 1)")
        _require("buffer", self.buffer, isinstance(self.buffer, (int, float)) and 0 <= self.buffer < 1,
                 "must be in [0, 1)")
        _nonnegative("friction", self.friction)


@dataclass(frozen=True)
class Shaking:
    """Container shaking (used by layers whose ``shake`` is not 'none' and by the
    'dense'/'compacted' protocols).

    Attributes:
        translational: random displacements in x, y, z.
        rotational: random rotations about the container's bottom centre.
        amplitude: max displacement as a fraction of the container's horizontal size.
        rotation: max rotation angle, radians.
        frequency: shaking steps (new random targets) per second, Hz.
        duration: longest shaking time per phase, simulated seconds.
        plateau_window: window over which the interior solid fraction must stop rising, s.
        plateau_tolerance: rise of the solid fraction that counts as a plateau: shaking stops
            when the mean over the last window exceeds the mean over the window before by less
            (see particula_mj.sim.compaction).
    """

    translational: bool = True
    rotational: bool = False
    amplitude: float = 0.005
    rotation: float = 0.005
    frequency: float = 20.0
    duration: float = 3.0
    plateau_window: float = 0.5
    plateau_tolerance: float = 0.001

    def __post_init__(self):
        _require("amplitude", self.amplitude,
                 isinstance(self.amplitude, (int, float)) and 0 <= self.amplitude < 0.5,
                 "must be in [0, 0.5) (fraction of the container size)")
        _require("rotation", self.rotation,
                 isinstance(self.rotation, (int, float)) and 0 <= self.rotation < 0.5,
                 "must be in [0, 0.5) radians")
        _positive("frequency", self.frequency)
        _positive("duration", self.duration)
        _positive("plateau_window", self.plateau_window)
        _nonnegative("plateau_tolerance", self.plateau_tolerance)


@dataclass(frozen=True)
class Lid:
    """A lid pressing the pack from above (added to the scene only when enabled).

    Attributes:
        enabled: add a lid.
        mode: 'pressure' (a force actuator pushes with pressure x area) or 'height' (the
            lid is pushed down to ``height``, with at most pressure x area).
        pressure: Pa; mode 'pressure': the pressure applied; mode 'height': the largest.
        height: metres above the container floor, for mode 'height'.
        mass: kg (inertia only: the lid's weight is compensated, its actuator sets the
            force); None gives the mass of a dead weight of pressure x area.
        press_time: longest press phase, simulated seconds.
    """

    enabled: bool = False
    mode: str = "pressure"
    pressure: float = 1000.0
    height: float | None = None
    mass: float | None = None
    press_time: float = 2.0

    def __post_init__(self):
        _choice("mode", self.mode, LID_MODES)
        _positive("pressure", self.pressure)
        if self.enabled and self.mode == "height":
            _positive("height", self.height)
        _positive("mass", self.mass, allow_none=True)
        _positive("press_time", self.press_time)


@dataclass(frozen=True)
class SolverSettings:
    """MuJoCo settings; None means "chosen from the preset and the grains".

    Attributes:
        preset: 'fast', 'balanced' or 'accurate' (see particula_mj.plan.presets).
        timestep: s; None: from the smallest grain (preset fraction of sqrt(d_min / g)).
        solver: 'Newton', 'CG' or 'PGS'.
        iterations: solver iterations.
        tolerance: solver tolerance.
        cone: 'pyramidal' or 'elliptic'.
        impratio: MuJoCo's ratio of the friction constraints' impedance to the normal one's
            (elliptic cones): 1 lets a contact below its friction limit creep (MuJoCo's
            friction is soft), larger values make friction harder, closer to Coulomb's
            stick; too large for the timestep diverges (see docs/presets.md).
        solref_timeconst: contact stiffness time constant, s (kept >= 2 x timestep).
        solimp: contact impedance (dmin, dmax, width).
        sleep: let settled grains sleep (MuJoCo's island sleeping).
        sleep_tolerance: MuJoCo sleep tolerance.
        settle_speed: m/s; a layer is at rest when every grain is slower, or no grain's mean
            speed over the rest rule's interval is (:mod:`particula_mj.sim.rest`).
        max_layer_time: simulated seconds allowed per layer before the run fails.
        deposition_rate: grains released per simulated second; None: as fast as the
            overlap-free spawn region allows.
        drop_height: release height above the pile top, in mean diameters.
        freeze_depth: burial freezing while grains are poured: a grain at rest whose top lies
            more than this many mean diameters under the pile's local free surface becomes
            static geometry, so only the surface layer is simulated (0: off). Phases that
            shake or press run with every grain live; frozen grains keep their poses and are
            live again for the output's contacts (see particula_mj.sim.burial).
        freeze_interval: simulated seconds between burial checks.
        threads: MuJoCo worker threads per simulation (collision and island solving in one
            step); None: the cores available to the process.
        quench_after: simulated seconds a rest phase (a layer's rest, settling after
            shaking) runs as it is before the grains' motion is damped (time constant twice
            the free-fall time over the smallest grain) until they are at rest: frictionless
            grains slide and rattle with no friction to stop them. inf: never.
        reopen_rounds: rounds of the re-open replay that ends every pack on backend 'cpu'
            (particula_mj.sim.settled_model): 2 lets a first round repair a pack whose
            grains move when woken; None: 1 for frictionless grains shaken without a lid
            (protocol 'dense'), whose grains never fall asleep again and never passed a
            second round, 2 otherwise.
    """

    preset: str = "balanced"
    timestep: float | None = None
    solver: str | None = None
    iterations: int | None = None
    tolerance: float | None = None
    cone: str | None = None
    impratio: float | None = None
    solref_timeconst: float | None = None
    solimp: tuple[float, float, float] | None = None
    sleep: bool | None = None
    sleep_tolerance: float | None = None
    settle_speed: float | None = None
    max_layer_time: float = 60.0
    deposition_rate: float | None = None
    drop_height: float = 2.0
    freeze_depth: float = 4.0
    freeze_interval: float = 0.1
    threads: int | None = None
    quench_after: float = 2.0
    reopen_rounds: int | None = None

    def __post_init__(self):
        _choice("preset", self.preset, PRESETS)
        _positive("timestep", self.timestep, allow_none=True)
        if self.solver is not None:
            _choice("solver", self.solver, SOLVERS)
        if self.iterations is not None:
            _require("iterations", self.iterations, isinstance(self.iterations, int) and self.iterations >= 1,
                     "must be an integer >= 1")
        _positive("tolerance", self.tolerance, allow_none=True)
        if self.cone is not None:
            _choice("cone", self.cone, CONES)
        if self.impratio is not None:
            _require("impratio", self.impratio, _is_number(self.impratio) and 1 <= self.impratio <= 100,
                     "must be a number from 1 to 100")
        _positive("solref_timeconst", self.solref_timeconst, allow_none=True)
        if self.solimp is not None:
            ok = (isinstance(self.solimp, (tuple, list)) and len(self.solimp) == 3
                  and all(_is_number(x) for x in self.solimp))
            _require("solimp", self.solimp, ok and 0 < self.solimp[0] <= self.solimp[1] < 1 and self.solimp[2] > 0,
                     "must be three numbers (dmin, dmax, width [m]) with 0 < dmin <= dmax < 1, width > 0")
        for name in ("sleep_tolerance", "settle_speed"):
            _positive(name, getattr(self, name), allow_none=True)
        _positive("max_layer_time", self.max_layer_time)
        _positive("deposition_rate", self.deposition_rate, allow_none=True)
        _positive("drop_height", self.drop_height)
        _nonnegative("freeze_depth", self.freeze_depth)
        _positive("freeze_interval", self.freeze_interval)
        _require("quench_after", self.quench_after, isinstance(self.quench_after, (int, float))
                 and not isinstance(self.quench_after, bool) and self.quench_after > 0,
                 "must be a number > 0 (inf: never)")
        if self.threads is not None:
            _require("threads", self.threads, isinstance(self.threads, int) and not isinstance(self.threads, bool)
                     and 1 <= self.threads <= MAX_THREADS, f"must be an integer from 1 to {MAX_THREADS}")
        if self.reopen_rounds is not None:
            _require("reopen_rounds", self.reopen_rounds, isinstance(self.reopen_rounds, int)
                     and not isinstance(self.reopen_rounds, bool) and self.reopen_rounds >= 1,
                     "must be an integer >= 1 (or omitted: chosen from the grains' friction and the protocol)")


@dataclass(frozen=True)
class PackSpec:
    """A whole pack.

    Attributes:
        name: label.
        grain_count: total number of grains.
        seed: root of every random choice.
        proportions_by: 'number' or 'volume' (how layer and group proportions count).
        protocol: 'loose' (pour, rest), 'dense' (pour, shake, rest) or 'compacted'
            (pour, shake, press, rest).
        layers: beds, deposited in order.
        container, shaking, lid, solver: see their classes.
        gravity: m/s^2.
    """

    name: str = "pack"
    grain_count: int = 200
    seed: int = 0
    proportions_by: str = "number"
    protocol: str = "loose"
    layers: tuple[Layer, ...] = (Layer(),)
    container: Container = field(default_factory=Container)
    shaking: Shaking = field(default_factory=Shaking)
    lid: Lid = field(default_factory=Lid)
    solver: SolverSettings = field(default_factory=SolverSettings)
    gravity: float = 9.81

    def __post_init__(self):
        _require("grain_count", self.grain_count, isinstance(self.grain_count, int) and self.grain_count >= 1,
                 "must be an integer >= 1")
        _seed("seed", self.seed)
        _choice("proportions_by", self.proportions_by, ("number", "volume"))
        _choice("protocol", self.protocol, PROTOCOLS)
        _require("layers", self.layers, len(self.layers) >= 1, "a pack needs at least one layer")
        _positive("gravity", self.gravity)
        if self.uses_lid:
            _require("lid.enabled", self.lid.enabled, self.container.open_top,
                     "a lid needs a container with open_top = true")
        if self.uses_lid and self.lid.mode == "height":
            _require("lid.height", self.lid.height, self.lid.height is not None and self.lid.height < self.container.size[2],
                     f"must be below the container height ({self.container.size[2]} m)")
        if self.uses_shaker:
            _require("shaking.translational", self.shaking.translational,
                     self.shaking.translational or self.shaking.rotational,
                     "shaking needs translational or rotational motion (or both) to be true")

    @property
    def uses_lid(self) -> bool:
        """The scene has a lid: asked for (``lid.enabled``) or implied by protocol 'compacted'."""
        return self.lid.enabled or self.protocol == "compacted"

    @property
    def uses_shaker(self) -> bool:
        """The container is shaken: by the protocol ('dense', 'compacted') or by a layer's ``shake``."""
        return self.protocol in ("dense", "compacted") or any(layer.shake != "none" for layer in self.layers)

    # -- editing -----------------------------------------------------------------------
    def with_value(self, path: str, value: Any) -> "PackSpec":
        """Return a copy with one field replaced; ``path`` is dotted, list items by index
        (``layers.0.groups.0.shape.amplitude``). String values are parsed as TOML values."""
        if isinstance(value, str):
            value = parse_value(value)
        data = to_dict(self)
        node: Any = data
        keys = path.split(".")
        if not all(keys):
            raise SpecError(path, value, "is not a dotted field path (an empty name between dots)")
        for depth, key in enumerate(keys):
            where = ".".join(keys[:depth])
            last = depth == len(keys) - 1
            if isinstance(node, list):
                if not (key.isdigit() and int(key) < len(node)):
                    raise SpecError(path, value, f"{where} has {len(node)} item(s): index it with 0 to {len(node) - 1}")
                key = int(key)
            elif not isinstance(node, dict):
                raise SpecError(path, value, f"{where} = {node!r} is a single value, it has no field {key!r}")
            if last:
                node[key] = value
            else:
                node = node[key] if isinstance(node, list) else node.setdefault(key, {})
        try:
            return from_dict(data, base_dir=None, strict=True)
        except (KeyError, IndexError, ValueError) as exc:
            if isinstance(exc, SpecError):
                raise
            raise SpecError(path, value, "is not a field of the spec") from exc


# -- dict / TOML conversion ---------------------------------------------------------------

def parse_value(text: str) -> Any:
    """A command-line value as TOML (``"0.3"`` -> 0.3, ``"[1, 2]"`` -> [1, 2]); text that is
    not a TOML value stays text."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def to_dict(obj: Any) -> Any:
    """Dataclass tree -> plain dict (tuples as lists, None fields dropped)."""
    if dataclasses.is_dataclass(obj):
        out = {}
        for f in fields(obj):
            v = getattr(obj, f.name)
            if v is None:
                continue
            out[f.name] = to_dict(v)
        return out
    if isinstance(obj, (tuple, list)):
        return [to_dict(v) for v in obj]
    return obj


_NESTED: dict[type, dict[str, type]] = {}


def _hints(cls: type) -> dict[str, Any]:
    if cls not in _NESTED:
        _NESTED[cls] = get_type_hints(cls)
    return _NESTED[cls]


def _build(cls: type, data: Any, path: str, base_dir: Path | None, strict: bool):
    if not isinstance(data, dict):
        raise SpecError(path or cls.__name__, data, f"must be a table of {cls.__name__} fields")
    hints = _hints(cls)
    known = {f.name for f in fields(cls)}
    unknown = sorted(set(data) - known)
    if unknown and strict:
        raise SpecError(f"{path}.{unknown[0]}" if path else unknown[0], data[unknown[0]],
                        f"unknown field of {cls.__name__}; allowed: {', '.join(sorted(known))}")
    kwargs = {}
    for name, value in data.items():
        if name not in known:
            continue
        sub = f"{path}.{name}" if path else name
        kwargs[name] = _convert(hints[name], value, sub, base_dir, strict)
    if cls in (GrainShape,) and base_dir is not None and kwargs.get("mesh_path"):
        kwargs["mesh_path"] = str((base_dir / kwargs["mesh_path"]).resolve()) if not Path(kwargs["mesh_path"]).is_absolute() else kwargs["mesh_path"]
    if cls in (SizeDistribution,) and base_dir is not None and kwargs.get("path"):
        kwargs["path"] = str((base_dir / kwargs["path"]).resolve()) if not Path(kwargs["path"]).is_absolute() else kwargs["path"]
    try:
        return cls(**kwargs)
    except SpecError as exc:
        raise exc.prefixed(path) from None
    except TypeError as exc:
        raise SpecError(path or cls.__name__, data, f"invalid {cls.__name__}: {exc}") from None


def _convert(hint: Any, value: Any, path: str, base_dir: Path | None, strict: bool):
    origin = get_origin(hint)
    args = get_args(hint)
    if dataclasses.is_dataclass(hint):
        return _build(hint, value, path, base_dir, strict)
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise SpecError(path, value, "must be a list")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(args[0], v, f"{path}[{i}]", base_dir, strict) for i, v in enumerate(value))
        if args and args[0] is float:
            for i, v in enumerate(value):
                if not _is_number(v):
                    raise SpecError(path, list(value), f"item {i} ({v!r}) must be a finite number")
            return tuple(float(v) for v in value)
        return tuple(value)
    if args and type(None) in args:  # Optional[X]
        inner = [a for a in args if a is not type(None)][0]
        return None if value is None else _convert(inner, value, path, base_dir, strict)
    if hint is float and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    if hint is float and not isinstance(value, (int, float)) or hint is float and isinstance(value, bool):
        raise SpecError(path, value, "must be a number")
    if hint is int and (not isinstance(value, int) or isinstance(value, bool)):
        raise SpecError(path, value, "must be an integer")
    if hint is bool and not isinstance(value, bool):
        raise SpecError(path, value, "must be true or false")
    if hint is str and not isinstance(value, str):
        raise SpecError(path, value, "must be a string")
    return value


def from_dict(data: dict, base_dir: Path | str | None = None, strict: bool = True) -> PackSpec:
    """Build a PackSpec from a plain dict (as parsed from TOML).

    Args:
        data: nested tables; lists of tables for ``layers`` and ``groups``.
        base_dir: folder relative paths (mesh files, PDF tables) are resolved against.
        strict: reject unknown fields.
    """
    return _build(PackSpec, data, "", Path(base_dir) if base_dir is not None else None, strict)


def load(path: str | Path) -> PackSpec:
    """Read a TOML spec file."""
    path = Path(path)
    if not path.is_file():
        raise SpecError("spec", str(path), "file not found")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise SpecError("spec", str(path), f"is not valid TOML ({exc})") from None
    return from_dict(data, base_dir=path.parent)


def dumps(spec: PackSpec) -> str:
    """PackSpec -> TOML text (round-trips through :func:`loads`)."""
    return tomli_w.dumps(to_dict(spec))


def loads(text: str, base_dir: Path | str | None = None) -> PackSpec:
    """TOML text -> PackSpec."""
    return from_dict(tomllib.loads(text), base_dir=base_dir)


def dump(spec: PackSpec, path: str | Path) -> None:
    """Write a TOML spec file."""
    from .io._atomic import write_text

    write_text(path, dumps(spec))


__all__ = [
    "SpecError", "GrainShape", "SizeDistribution", "GrainGroup", "Layer", "Container", "Shaking",
    "Lid", "SolverSettings", "PackSpec", "load", "loads", "dump", "dumps", "from_dict", "to_dict",
    "replace",
]
