"""Read Particula parameter files (``Parameters.txt`` + its PDF folder) into a PackSpec.

Particula (Al Ibrahim et al., 2019) is a Unity/PhysX program configured by a text file of
``Key = Value`` lines (lines starting with ``-`` are section rules). :func:`read_parameters`
maps every parameter to the spec or explains why it does not transfer; :data:`.mapping.MAPPING`
is that table as data (``docs/particula.md`` renders it with :func:`.mapping.mapping_markdown`).

Units. Particula has no units: its grains are about one Unity unit across under Unity's
gravity of 9.81 units/s^2, i.e. metre-sized boulders if taken literally. We read one unit as
``length_scale`` metres (default 0.01: a 1-unit grain is 1 cm) and keep g = 9.81 m/s^2.
Rigid grains under gravity have no other length scale (friction and restitution are
dimensionless, mass cancels), so the pack's geometry, porosity and coordination are
invariant under this change (Froude similarity) when times scale with sqrt(length_scale)
and rates with its inverse: wait times x 0.1, deposition rate and shaking frequency x 10 for
the default. Wall-clock time is not invariant: smaller grains need smaller MuJoCo steps.

Axes. Unity is y-up and left-handed; Particula's ``[x y z]`` vectors become our (x, z, y)
(z up, right-handed), the same swap Particula's own Results.dat applies.

References:
    Al Ibrahim, M. A., Kerimov, A., Mukerji, T., Mavko, G. (2019), Particula: A simulator
    tool for computational rock physics of granular media, Geophysics 84(3), F85-F95.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from ... import spec as specmod
from ...grains.distributions import split_counts, table_support
from ...spec import (Container, GrainGroup, GrainShape, Layer, Lid, PackSpec, Shaking, SizeDistribution,
                   SolverSettings, SpecError)
from .._atomic import write_text
from .mapping import _G, _PATTERNS, _SPELLING, LENGTH_SCALE, MAPPING, MAX_RESTITUTION, MAX_SHAKE_FREQUENCY

# -- reading the file -------------------------------------------------------------------------

_NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
_REQUIRED = object()


@dataclass(frozen=True)
class _Entry:
    value: str
    line: int
    spelled: str


class _Params:
    """The parsed ``Key = Value`` lines, with typed getters that name key and line on error."""

    def __init__(self, path: Path):
        self.path = path
        self.name = path.name
        self.notes: list[str] = []
        self.entries: dict[str, _Entry] = {}
        self.used: set[str] = set()
        raw = path.read_bytes()
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError:
            text = raw.decode("latin-1")
        for lineno, line in enumerate(text.splitlines(), start=1):
            if not line.strip() or line.lstrip().startswith("-"):
                continue
            if "=" not in line:
                raise SpecError(f"{self.name} line {lineno}", line.strip(),
                                "expected 'Key = Value' (or a section line starting with '-')")
            spelled, value = (s.strip() for s in line.split("=", 1))
            key = _SPELLING.get(spelled, spelled)
            if key != spelled:
                self.notes.append(f"{self.name} line {lineno}: '{spelled}' read as '{key}' "
                                  "(the spelling of Particula before 1.2)")
            if key in self.entries:
                first = self.entries[key]
                if first.value != value:
                    self.notes.append(f"{self.name} line {lineno}: '{key}' repeats line {first.line} with "
                                      f"another value ({value!r}); the first ({first.value!r}) is used, as in "
                                      "Particula")
                continue
            self.entries[key] = _Entry(value, lineno, spelled)

    # errors and raw access
    def where(self, key: str) -> str:
        e = self.entries.get(key)
        return f"{self.name} line {e.line}" if e else f"{self.name} (missing)"

    def error(self, key: str, value: Any, allowed: str) -> SpecError:
        return SpecError(key, value, f"{allowed} ({self.where(key)})")

    def raw(self, key: str, default: Any = _REQUIRED) -> str | None:
        self.used.add(key)
        if key in self.entries:
            return self.entries[key].value
        if default is _REQUIRED:
            raise SpecError(key, None, f"required parameter missing from {self.name}")
        self.notes.append(f"{self.name}: '{key}' is missing (Particula would stop); using {default!r}")
        return None

    # typed getters
    def text(self, key: str, default: Any = _REQUIRED) -> str:
        v = self.raw(key, default)
        return default if v is None else v

    def number(self, key: str, default: Any = _REQUIRED, minimum: float | None = None) -> float:
        v = self.raw(key, default)
        if v is None:
            return float(default)
        if not _NUMBER.match(v):
            raise self.error(key, v, "must be a number")
        x = float(v)
        if minimum is not None and x < minimum:
            raise self.error(key, x, f"must be >= {minimum:g}")
        return x

    def integer(self, key: str, default: Any = _REQUIRED, minimum: int | None = None) -> int:
        v = self.raw(key, default)
        if v is None:
            return int(default)
        if not re.match(r"^[+-]?\d+$", v):
            raise self.error(key, v, "must be an integer")
        x = int(v)
        if minimum is not None and x < minimum:
            raise self.error(key, x, f"must be an integer >= {minimum}")
        return x

    def boolean(self, key: str, default: Any = _REQUIRED) -> bool:
        v = self.raw(key, default)
        if v is None:
            return bool(default)
        if v.lower() not in ("true", "false"):
            raise self.error(key, v, "must be True or False")
        return v.lower() == "true"

    def vector3(self, key: str, default: Any = _REQUIRED) -> tuple[float, float, float]:
        v = self.raw(key, default)
        if v is None:
            return tuple(default)
        parts = v.strip().lstrip("[").rstrip("]").replace(",", " ").split()
        if not (v.strip().startswith("[") and v.strip().endswith("]") and len(parts) == 3
                and all(_NUMBER.match(p) for p in parts)):
            raise self.error(key, v, "must be a vector '[x y z]' of three numbers")
        return tuple(float(p) for p in parts)

    def choice(self, key: str, options: dict[str, str], default: Any = _REQUIRED) -> str:
        v = self.raw(key, default)
        if v is None:
            return options[_squash(default)]
        got = options.get(_squash(v))
        if got is None:
            raise self.error(key, v, "must be one of " + ", ".join(sorted({_title(k) for k in options})))
        return got


def _squash(s: str) -> str:
    return re.sub(r"[\s_]", "", s).lower()


_TITLES = {"box": "Box", "cylinder": "Cylinder", "sphere": "Sphere", "realistic": "Realistic", "cube": "Cube",
           "deformedcube": "DeformedCube", "random": "Random", "finingupward": "FiningUpward",
           "coarseningupward": "CoarseningUpward", "fu": "FiningUpward", "cu": "CoarseningUpward",
           "byvolume": "ByVolume", "byradiusin": "ByRadiusIn", "byradiusout": "ByRadiusOut"}


def _title(k: str) -> str:
    return _TITLES.get(k, k)


_CONTAINERS = {"box": "box", "cylinder": "cylinder"}
_TYPES = {"sphere": "sphere", "realistic": "perlin", "cube": "box", "deformedcube": "deformed_cube"}
_GRADINGS = {"random": "random", "finingupward": "fining_upward", "coarseningupward": "coarsening_upward",
             "fu": "fining_upward", "cu": "coarsening_upward"}
_RESIZE = {"byvolume": "volume", "byradiusin": "inside_sphere", "byradiusout": "contains_sphere"}
# RealisticOperations' own defaults, used when a key is missing from the Parameters string
_PERLIN_DEFAULTS = {"amplitude": 0.05, "frequency": 1.0, "lacunarity": 2.0, "octavecount": 6.0,
                    "persistence": 0.5, "resizetype": "ByVolume"}


def _grain_parameters(params: _Params, key: str, kind: str) -> dict[str, Any]:
    """Parse 'Amplitude = .1, Frequency = 1, ..., ResizeType = ByVolume' for Perlin-type grains."""
    text = params.text(key, "")
    if kind not in ("perlin", "deformed_cube"):
        if text.strip():
            params.notes.append(f"{params.where(key)}: '{key}' is ignored for this grain type, as in Particula")
        return {}
    found: dict[str, str] = {}
    for part in text.split(","):
        if not part.strip():
            continue
        if "=" not in part:
            raise params.error(key, text, f"'{part.strip()}' is not 'Name = value'")
        name, value = (s.strip() for s in part.split("=", 1))
        found[name.lower()] = value
    out: dict[str, Any] = {}
    for name, default in _PERLIN_DEFAULTS.items():
        if name not in found:
            params.notes.append(f"{params.where(key)}: {name} missing from '{key}'; using Particula's "
                                f"default {default}")
            found[name] = str(default)
    for name, value in found.items():
        if name == "resizetype":
            sizing = _RESIZE.get(_squash(value))
            if sizing is None:
                raise params.error(key, value, "ResizeType must be ByVolume, ByRadiusIn or ByRadiusOut")
            out["sizing"] = sizing
        elif name == "seed":
            params.notes.append(f"{params.where(key)}: Seed = {value} ignored; grain shapes come from the "
                                "pack's seed")
        elif name in _PERLIN_DEFAULTS:
            nums = value.strip().lstrip("[").rstrip("]").split()
            if not nums or len(nums) > 2 or not all(_NUMBER.match(n) for n in nums):
                raise params.error(key, value, f"{name} must be a number or a range '[a b]'")
            x = sum(float(n) for n in nums) / len(nums)
            if len(nums) == 2 and nums[0] != nums[1]:
                params.notes.append(f"{params.where(key)}: {name} range {value} (drawn per grain in Particula) "
                                    f"becomes its midpoint {x:g}")
            field = {"octavecount": "octaves"}.get(name, name)
            out[field] = int(round(x)) if field == "octaves" else x
        else:
            params.notes.append(f"{params.where(key)}: unknown grain parameter '{name}' ignored")
    return out


def _resolve_pdf(params: _Params, name: str, key: str) -> Path:
    project = params.text("Project Folder Path", "./").replace("\\", "/")
    folder = params.text("PDF Folder Name", "PDFs").replace("\\", "/")
    here = params.path.resolve().parent
    tried = []
    for base in (here, here.parent):
        root = Path(project) if Path(project).is_absolute() else base / project
        candidate = (root / folder / f"{name}.txt").resolve()
        tried.append(str(candidate))
        if candidate.is_file():
            if base != here:
                params.notes.append(f"{params.where(key)}: PDF '{name}' found beside the parameter file's "
                                    f"folder (Particula's executable layout): {candidate}")
            return candidate
        if Path(project).is_absolute():
            break
    raise params.error(key, name, "PDF file not found; looked for " + " and ".join(tried))


def _build(params: _Params, cls, keys: dict[str, str], **kwargs):
    """Construct ``cls``; a SpecError is re-raised naming the Particula key of the bad field
    (``keys`` maps field names to keys; the first key stands for the others)."""
    try:
        return cls(**kwargs)
    except SpecError as exc:
        field = exc.field.split(".")[0]
        key = keys.get(field, next(iter(keys.values())))
        raise SpecError(f"{key} -> {cls.__name__}.{exc.field}", exc.value,
                        f"{exc.allowed} ({params.where(key)})") from None


def _clean(x: float) -> float:
    """Round away binary noise from unit conversion (0.30000000000000004 -> 0.3)."""
    return float(f"{x:.12g}")


def _particula_round(x: float) -> int:
    return int(round(x))  # Mathf.RoundToInt and Python's round both round half to even


# -- the mapping ------------------------------------------------------------------------------

def read_parameters(path: str | Path, *, length_scale: float = LENGTH_SCALE, seed: int = 0,
                    max_shake_frequency: float = MAX_SHAKE_FREQUENCY, buffer: float | None = None,
                    with_notes: bool = False) -> PackSpec | tuple[PackSpec, list[str]]:
    """Read a Particula ``Parameters.txt`` into a :class:`PackSpec`.

    Args:
        path: the parameter file. Its PDF folder is ``<Project Folder Path>/<PDF Folder
            Name>`` relative to the file's folder (then to its parent, where Particula's
            executable keeps ``PDFs/`` next to ``Particula_Data/``).
        length_scale: metres per Particula length unit (> 0). Times are scaled by
            sqrt(length_scale), rates by its inverse (Froude similarity).
        seed: the spec's seed (Particula's runs are unseeded).
        max_shake_frequency: cap on the mapped shaking frequency, Hz. Particula moves the
            container to a new random offset every physics step (100 Hz for Fixed Delta
            Time 0.01, 1000 Hz after Froude scaling at 1 cm); position actuators cannot
            follow that, so the frequency is capped and the amplitude kept.
        buffer: ``container.buffer``, the share of the auto-sized container's height left
            above the expected pack; None: the spec's default. Particula's own container has
            none (0.0) and lets the pile rise above its rim; particula_mj requires every grain
            inside, and small packs come out looser than Estimated Porosity (wall effects).
        with_notes: also return the notes.

    Returns:
        The spec, or ``(spec, notes)`` with ``with_notes``: notes are strings naming the file
        and line of every parameter that was misspelled, unknown, missing, clamped, or does
        not transfer with a value that matters.

    Raises:
        SpecError: a missing file or required key, a malformed line or value (named with its
            line), a PDF file not found or malformed.
    """
    path = Path(path)
    if not path.is_file():
        raise SpecError("parameters", str(path), "Particula parameter file not found")
    if not (isinstance(length_scale, (int, float)) and math.isfinite(length_scale) and length_scale > 0):
        raise SpecError("length_scale", length_scale, "must be a number > 0 (metres per Particula unit)")
    if buffer is not None and not (isinstance(buffer, (int, float)) and 0 <= buffer < 1):
        raise SpecError("buffer", buffer, "must be in [0, 1) (share of the container height left free)")
    p = _Params(path)
    notes = p.notes
    if "Notes" in p.entries:
        notes.insert(0, f"Notes: {p.text('Notes')}")
    time_scale = math.sqrt(length_scale)

    # container
    kind = p.choice("Container Type", _CONTAINERS)
    sx, sy, sz = p.vector3("Container Scale")
    if min(sx, sy, sz) <= 0:
        raise p.error("Container Scale", [sx, sy, sz], "all three sizes must be > 0")
    if kind == "cylinder":
        d = sx if sx == sz else math.sqrt(sx * sz)
        if sx != sz:
            notes.append(f"{p.where('Container Scale')}: elliptic cylinder [{sx:g} {sy:g} {sz:g}] becomes a "
                         f"circle of equal area, diameter {d:g}")
        size = (_clean(d * length_scale), _clean(d * length_scale), _clean(sy * length_scale))
    else:
        size = (_clean(sx * length_scale), _clean(sz * length_scale), _clean(sy * length_scale))
    wall_friction = p.number("Container Dynamic Friction", 0.6, minimum=0)
    wall_static = p.number("Container Static Friction", 0.6, minimum=0)
    if wall_static != wall_friction:
        notes.append(f"{p.where('Container Static Friction')}: static friction {wall_static:g} differs from "
                     f"dynamic {wall_friction:g}; MuJoCo uses one coefficient, the dynamic one")
    wall_bounce = p.number("Container Bounciness", 0.0, minimum=0)
    if wall_bounce > 0:
        notes.append(f"{p.where('Container Bounciness')}: Container Bounciness = {wall_bounce:g} has no spec "
                     "field; grain-wall contacts use the grains' restitution")
    buffer_length = p.number("Buffer Length", 0.0, minimum=0)
    if buffer_length > 0:
        notes.append(f"{p.where('Buffer Length')}: Buffer Length = {buffer_length:g} units is Particula's "
                     "horizontal spawn margin; not transferred")
    head_room = Container().buffer if buffer is None else buffer
    if p.boolean("Modify Scale Automatically", False):
        notes.append(f"{p.where('Modify Scale Automatically')}: Particula's auto-sized container holds "
                     f"exactly the expected bulk volume; container.buffer = {head_room:g} leaves that share of "
                     "its height free, since every grain must end inside the container")
    container = _build(p, Container, {"kind": "Container Type", "size": "Container Scale",
                                      "estimated_porosity": "Estimated Porosity",
                                      "friction": "Container Dynamic Friction"}, kind=kind, size=size,
                       auto_size=p.boolean("Modify Scale Automatically", False),
                       estimated_porosity=p.number("Estimated Porosity", 0.3), buffer=head_room,
                       friction=wall_friction, open_top=True)

    # simulation parameters: notes only
    fixed_dt = p.number("Fixed Delta Time", 0.02)
    if fixed_dt <= 0:
        raise p.error("Fixed Delta Time", fixed_dt, "must be > 0")
    time_speedup = p.number("Time Scale", 1.0, minimum=0)
    frame_rate = p.number("Target Frame Rate", 30.0)
    bounce_threshold = p.number("Bounce Threshold", 2.0, minimum=0)
    solver_notes = [f"{k} = {p.text(k)}" for k in ("Fixed Delta Time", "Solver Iteration Count",
                    "Velocity Solver Iteration Count", "Sleep Threshold", "Contact Offset") if k in p.entries]
    for k in ("Solver Iteration Count", "Velocity Solver Iteration Count", "Sleep Threshold", "Contact Offset"):
        p.used.add(k)
    if solver_notes:
        notes.append(f"{path.name}: PhysX settings not transferred ({', '.join(solver_notes)}); the MuJoCo "
                     "timestep, solver and sleep settings come from solver.preset and the grain sizes")
    if "Bounce Threshold" in p.entries:
        notes.append(f"{p.where('Bounce Threshold')}: PhysX did not bounce contacts slower than "
                     f"{bounce_threshold:g} units/s ({bounce_threshold * time_scale:.3g} m/s at this scale; a "
                     f"fall of 10 units ends at {math.sqrt(2 * _G * 10):.3g} units/s), so Particula's "
                     "effective restitution was mostly 0; restitution keeps the Bounciness value")

    # shaking
    shake_t = p.boolean("Shake Transversely", False)
    shake_r = p.boolean("Shake Rotationally", False)
    frac = p.number("Shaking Fraction", 0.002, minimum=0)
    rfrac = p.number("Shaking Rotation Fraction", 0.002, minimum=0)
    for key, value in (("Shaking Fraction", frac), ("Shaking Rotation Fraction", rfrac)):
        if value > 0.1:
            notes.append(f"{p.where(key)}: {value:g} clamped to 0.1, as Particula does")
    frac, rfrac = min(frac, 0.1), min(rfrac, 0.1)
    shaking_on = shake_t or shake_r
    step = fixed_dt if not (time_speedup > 0 and frame_rate > 0) else min(fixed_dt, time_speedup / frame_rate)
    particula_hz = 1.0 / step
    shake_hz = particula_hz / time_scale
    if shaking_on and shake_hz > max_shake_frequency:
        notes.append(f"{p.where('Fixed Delta Time')}: Particula re-targets the shaking container every "
                     f"physics step ({particula_hz:g} Hz, {shake_hz:g} Hz after Froude scaling); capped at "
                     f"{max_shake_frequency:g} Hz, amplitude kept")
    shake_hz = _clean(min(shake_hz, max_shake_frequency))

    # deposition
    rate = p.number("Deposition Rate Per Sec", 10.0)
    if rate <= 0:
        raise p.error("Deposition Rate Per Sec", rate, "must be > 0 grains per second")
    if not p.boolean("Automatic Deposition", True):
        notes.append(f"{p.where('Automatic Deposition')}: Automatic Deposition = False (Particula waits for "
                     "key presses); grains are deposited automatically")

    # beds and grain groups
    by_volume = p.boolean("Use Volume Proportion", False)
    if by_volume:
        notes.append(f"{p.where('Use Volume Proportion')}: bed and group proportions count by volume; "
                     "Particula also reads the PDF weights as volume fractions, which SizeDistribution "
                     "cannot express yet: the PDF weights are used as number fractions")
    goal = p.integer("Grain Count Goal", minimum=1)
    n_beds = p.integer("Number of Beds", minimum=1)
    layers: list[Layer] = []
    particula_total = 0
    for b in range(1, n_beds + 1):
        pre = f"Bed {b}"
        bed_name = p.text(f"{pre} Name", pre)
        bed_prop = p.number(f"{pre} Proportion", minimum=0)
        wait = p.number(f"{pre} Wait After Deposition", 10.0, minimum=0)
        cement = p.boolean(f"{pre} Cement After Deposition", False)
        disappear = p.boolean(f"{pre} Disappear After Deposition", False)
        if cement and disappear:
            notes.append(f"{p.where(pre + ' Cement After Deposition')}: bed {b} cements and disappears; "
                         "it disappears (cement = false)")
            cement = False
        n_groups = p.integer(f"{pre} Number of Grains", minimum=1)
        groups: list[GrainGroup] = []
        bed_count = _particula_round(goal * bed_prop)
        for g in range(1, n_groups + 1):
            group = _grain_group(p, b, g, length_scale)
            if group is None:
                continue
            particula_total += _particula_round(bed_count * group.proportion)
            groups.append(group)
        if bed_prop == 0:
            notes.append(f"{p.where(pre + ' Proportion')}: bed {b} has proportion 0 and is dropped")
            continue
        if not groups:
            raise p.error(f"{pre} Number of Grains", n_groups, f"bed {b} needs a grain group of proportion > 0")
        layers.append(_build(p, Layer, {"name": f"{pre} Name", "proportion": f"{pre} Proportion",
                                        "rest_time": f"{pre} Wait After Deposition"}, name=bed_name, proportion=bed_prop, groups=tuple(groups),
                             rest_time=_clean(wait * time_scale), cement=cement, disappear=disappear,
                             shake="both" if shaking_on else "none"))
    if not layers:
        raise p.error("Number of Beds", n_beds, "at least one bed needs a proportion > 0")
    if not by_volume and particula_total != goal:
        notes.append(f"{p.where('Grain Count Goal')}: Particula's per-bed and per-group rounding would make "
                     f"{particula_total} grains; grain_count = {goal} (largest-remainder split)")

    rests = [layer.rest_time for layer in layers]
    shaking = _build(p, Shaking, {"amplitude": "Shaking Fraction", "rotation": "Shaking Rotation Fraction",
                                  "frequency": "Fixed Delta Time", "duration": "Bed 1 Wait After Deposition"},
                     translational=shake_t, rotational=shake_r,
                     amplitude=frac, rotation=math.pi * rfrac, frequency=shake_hz,
                     duration=max(rests) if max(rests) > 0 else Shaking().duration)
    mapped_rate = _clean(rate / time_scale)
    per_layer = split_counts(goal, [layer.proportion for layer in layers])
    longest = max(n / mapped_rate + layer.rest_time + (shaking.duration if shaking_on else 0.0)
                  for n, layer in zip(per_layer, layers))
    max_layer_time = SolverSettings().max_layer_time
    if 2 * longest > max_layer_time:
        max_layer_time = float(math.ceil(2 * longest))
        notes.append(f"{p.where('Deposition Rate Per Sec')}: the longest layer needs about {longest:.3g} s "
                     f"simulated at {mapped_rate:g} grains/s; solver.max_layer_time = {max_layer_time:g} s")
    solver = _build(p, SolverSettings, {"deposition_rate": "Deposition Rate Per Sec"}, deposition_rate=mapped_rate,
                    max_layer_time=max_layer_time)

    frictions = {grp.friction for layer in layers for grp in layer.groups}
    if frictions != {container.friction}:
        notes.append(f"{path.name}: grain friction {sorted(frictions)} and wall friction {container.friction:g} "
                     "differ: PhysX averaged them (Friction Combine = Average), MuJoCo takes the larger")

    # keys present but not used
    known = {e.key for e in MAPPING}
    for key, entry in p.entries.items():
        if key in p.used or key in known:
            continue
        match = next((m for e, pat in _PATTERNS if (m := pat.match(key))), None)
        if match is None:
            notes.append(f"{path.name} line {entry.line}: unknown parameter '{entry.spelled}' ignored")
            continue
        nums = [int(x) for x in match.groups() if x is not None]
        if nums and (nums[0] > n_beds or (len(nums) > 1 and nums[1] > _groups_of(p, nums[0]))):
            notes.append(f"{path.name} line {entry.line}: '{key}' ignored (beyond Number of Beds / Number "
                         "of Grains)")

    spec = _build(p, PackSpec, {"grain_count": "Grain Count Goal"}, name=path.stem, grain_count=goal, seed=seed,
                  proportions_by="volume" if by_volume else "number",
                  protocol="dense" if shaking_on else "loose", layers=tuple(layers),
                  container=container, shaking=shaking, lid=Lid(enabled=False), solver=solver, gravity=_G)
    notes = list(dict.fromkeys(notes))  # drop repeats (e.g. one per grain group), keep order
    return (spec, notes) if with_notes else spec


def _groups_of(p: _Params, b: int) -> int:
    e = p.entries.get(f"Bed {b} Number of Grains")
    return int(e.value) if e is not None and re.match(r"^\d+$", e.value) else 0


def _grain_group(p: _Params, b: int, g: int, length_scale: float) -> GrainGroup | None:
    pre = f"Bed {b} Grain {g}"
    name = p.text(f"{pre} Name", pre)
    prop = p.number(f"{pre} Proportion", minimum=0)
    kind = p.choice(f"{pre} Type", _TYPES)
    shape_kw = _grain_parameters(p, f"{pre} Parameters", kind)
    ax, ay, az = p.vector3(f"{pre} Scale", (1.0, 1.0, 1.0))
    if min(ax, ay, az) <= 0:
        raise p.error(f"{pre} Scale", [ax, ay, az], "all three scales must be > 0")
    stretch = (ax * ay * az) ** (1 / 3)
    factor = stretch
    if (ax, ay, az) != (1.0, 1.0, 1.0):
        if kind == "sphere":
            kind = "ellipsoid"
            shape_kw.update(semi_axes=(ax, az, ay), sizing="volume")
        elif kind == "box":
            shape_kw.update(box_ratios=(ax, az, ay))
        else:
            p.notes.append(f"{p.where(pre + ' Scale')}: Scale [{ax:g} {ay:g} {az:g}] cannot stretch a "
                           f"{kind} grain; equal-volume isotropic grains are used")
    if kind == "box":
        shape_kw["sizing"] = "volume"
        factor *= (6 / math.pi) ** (1 / 3)  # Particula's cube of side D has the volume of our D' sphere
    elif kind == "deformed_cube":
        factor *= (6 / math.pi) ** (1 / 3)  # its resize targets the unit cube's volume / radius
    elif kind == "sphere":
        shape_kw["sizing"] = "volume"
    shape = _build(p, GrainShape, {"kind": f"{pre} Type", "box_ratios": f"{pre} Scale",
                                   "semi_axes": f"{pre} Scale"} if not shape_kw.get("octaves") else
                   {"kind": f"{pre} Parameters"}, kind=kind, **shape_kw)

    pdf_key = f"{pre} PDF"
    pdf_path = _resolve_pdf(p, p.text(pdf_key), pdf_key)
    mult = p.number(f"{pre} PDF Multiplier", 1.0)
    offset = p.number(f"{pre} PDF Offset", 0.0)
    if mult <= 0:
        raise p.error(f"{pre} PDF Multiplier", mult, "must be > 0")
    size = _build(p, SizeDistribution, {"path": pdf_key, "multiplier": f"{pre} PDF Multiplier",
                                        "offset": f"{pre} PDF Offset"}, kind="table", path=str(pdf_path),
                  multiplier=_clean(mult * length_scale * factor), offset=_clean(offset * length_scale * factor))
    try:
        table_support(size)
    except SpecError as exc:
        raise SpecError(pdf_key, str(pdf_path), f"{exc.allowed} ({p.where(pdf_key)})") from None

    density = p.number(f"{pre} Density", 2650.0)
    friction = p.number(f"{pre} Dynamic Friction", 0.6, minimum=0)
    static = p.number(f"{pre} Static Friction", 0.6, minimum=0)
    if static != friction:
        p.notes.append(f"{p.where(pre + ' Static Friction')}: static friction {static:g} differs from dynamic "
                       f"{friction:g}; MuJoCo uses one coefficient, the dynamic one")
    bounce = p.number(f"{pre} Bounciness", 0.0, minimum=0)
    if bounce > MAX_RESTITUTION:
        p.notes.append(f"{p.where(pre + ' Bounciness')}: Bounciness {bounce:g} clamped to restitution "
                       f"{MAX_RESTITUTION}")
        bounce = MAX_RESTITUTION
    grading = p.choice(f"{pre} Deposition Type", _GRADINGS, "Random")
    for key in ("Exact Vertical Creation", "Disappear At Bottom"):
        if p.boolean(f"{pre} {key}", False):
            p.notes.append(f"{p.where(pre + ' ' + key)}: '{key} = True' has no equivalent and is ignored "
                           "(Particula 1.12-1.13 also read this key and its neighbour swapped)")
    for key in ("Friction Combine", "Bounce Combine", "Color Type", "Base Color", "Secondary Color"):
        p.used.add(f"{pre} {key}")
    if prop == 0:
        p.notes.append(f"{p.where(pre + ' Proportion')}: grain group {g} of bed {b} has proportion 0 and is "
                       "dropped")
        return None
    return _build(p, GrainGroup, {"proportion": f"{pre} Proportion", "density": f"{pre} Density",
                                  "friction": f"{pre} Dynamic Friction", "restitution": f"{pre} Bounciness",
                                  "name": f"{pre} Name"}, name=name, shape=shape, size=size, proportion=prop,
                  density=density, friction=friction, restitution=bounce, grading=grading)


# -- conversion to TOML -----------------------------------------------------------------------

def _relative_paths(spec: PackSpec, base: Path) -> PackSpec:
    def rel(p: str | None) -> str | None:
        if not p:
            return p
        try:
            return os.path.relpath(p, base).replace(os.sep, "/")
        except ValueError:  # another drive on Windows
            return p

    layers = tuple(replace(layer, groups=tuple(
        replace(g, size=replace(g.size, path=rel(g.size.path)),
                shape=replace(g.shape, mesh_path=rel(g.shape.mesh_path))) for g in layer.groups))
        for layer in spec.layers)
    return replace(spec, layers=layers)


def convert(parameters_path: str | Path, toml_path: str | Path, **kwargs) -> list[str]:
    """Write the spec equivalent to a Particula parameter file as TOML.

    PDF paths are written relative to the TOML file's folder, so ``spec.load`` of the result
    gives back the same spec as :func:`read_parameters`. The notes are written as comments
    at the top. The file is written to a temporary name and renamed.

    Args:
        parameters_path: the Particula ``Parameters.txt``.
        toml_path: the spec file to write.
        **kwargs: ``length_scale``, ``seed``, ``max_shake_frequency``, ``buffer`` (see
            :func:`read_parameters`).

    Returns:
        The notes.
    """
    spec, notes = read_parameters(parameters_path, with_notes=True, **kwargs)
    toml_path = Path(toml_path)
    out_dir = toml_path.resolve().parent
    text = specmod.dumps(_relative_paths(spec, out_dir))
    header = [f"# Converted from Particula parameters {Path(parameters_path).name} by particula_mj.",
              "# One Particula length unit = "
              f"{kwargs.get('length_scale', LENGTH_SCALE):g} m; times scaled by its square root.", "#"]
    header += [f"# - {n}".replace("\n", " ") for n in notes]
    write_text(toml_path, "\n".join(header) + "\n\n" + text)
    return notes


__all__ = ["read_parameters", "convert"]
