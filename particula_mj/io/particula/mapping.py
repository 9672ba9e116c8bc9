"""Every Particula parameter and what becomes of it in a PackSpec: :data:`MAPPING`, as data.

``docs/particula.md`` renders the table with :func:`mapping_markdown`; :mod:`.parameters`
reads files with it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

LENGTH_SCALE = 0.01
"""Default metres per Particula (Unity) length unit."""
MAX_SHAKE_FREQUENCY = 50.0
"""Default cap on the mapped shaking frequency, Hz (see :func:`read_parameters`)."""
MAX_RESTITUTION = 0.95
"""Bounciness above this is clamped (the spec needs restitution < 1)."""
_G = 9.81


@dataclass(frozen=True)
class MappingEntry:
    """One Particula parameter and what becomes of it.

    Attributes:
        key: the parameter name; ``{b}`` / ``{g}`` stand for the bed and grain-group numbers.
        section: the file section it sits in.
        target: the spec field(s) it sets, or '-' when it does not transfer.
        rule: how the value maps, or why it is ignored.
        aliases: other spellings accepted (Particula before 1.2 misspelled some keys).
    """

    key: str
    section: str
    target: str
    rule: str
    aliases: tuple[str, ...] = ()

    def pattern(self) -> re.Pattern:
        """Regex matching the key (and its aliases) with any bed/group numbers."""
        alts = "|".join(re.escape(k).replace(r"\{b\}", r"(\d+)").replace(r"\{g\}", r"(\d+)")
                        for k in (self.key, *self.aliases))
        return re.compile(f"^(?:{alts})$")


_E = MappingEntry
MAPPING: tuple[MappingEntry, ...] = (
    _E("Notes", "project", "-", "Free text; returned as the first note."),
    # container
    _E("Container Type", "container", "container.kind", "Box -> 'box', Cylinder -> 'cylinder' (any case)."),
    _E("Container Scale", "container", "container.size",
       "[x y z], Unity units, y up -> (x, z, y) x length_scale m. A cylinder's diameter is x (an elliptic "
       "x != z becomes the circle of equal area)."),
    _E("Container Dynamic Friction", "container", "container.friction", "Unchanged."),
    _E("Container Static Friction", "container", "-",
       "MuJoCo has one Coulomb coefficient (the dynamic one is used); noted when they differ."),
    _E("Container Bounciness", "container", "-",
       "No wall restitution in the spec (MuJoCo contact damping is set per grain); noted."),
    _E("Modify Scale Automatically", "container", "container.auto_size",
       "Unchanged: the size is scaled, proportions kept, to the expected bulk volume."),
    _E("Estimated Porosity", "container", "container.estimated_porosity", "Unchanged."),
    _E("Buffer Length", "container", "-",
       "Particula's is a margin (Unity units) that shrinks the horizontal spawn area; not transferred "
       "(our spawner keeps grains off the walls by their own radius; noted when > 0). container.buffer "
       "(head room above the expected pack) is the spec's default, argument buffer: Particula's container "
       "has none and lets the pile rise above the rim, which particula_mj forbids."),
    _E("Background Color", "container", "-", "Display only."),
    # simulation
    _E("Fixed Delta Time", "simulation", "(shaking.frequency)",
       "PhysX step; not transferred (our timestep comes from the smallest grain). Particula shakes once "
       "per step, so it sets the shaking frequency."),
    _E("Solver Iteration Count", "simulation", "-", "PhysX position iterations; do not transfer (noted)."),
    _E("Velocity Solver Iteration Count", "simulation", "-", "PhysX velocity iterations; do not transfer."),
    _E("Sleep Threshold", "simulation", "-",
       "PhysX sleep energy (units^2/s^2); sleeping and settle thresholds come from the solver preset."),
    _E("Bounce Threshold", "simulation", "-",
       "PhysX: contacts slower than this (units/s) do not bounce; noted with its Froude-scaled value.",
       ("Bounce Threashold",)),
    _E("Time Scale", "simulation", "(shaking.frequency)",
       "Wall-clock speed-up; only bounds Particula's frames per simulated second (its shaking rate)."),
    _E("Target Frame Rate", "simulation", "(shaking.frequency)", "Display rate; as Time Scale."),
    _E("Contact Offset", "simulation", "-", "PhysX contact distance; MuJoCo margins are set by the scene."),
    # shaking
    _E("Shake Transversely", "shaking", "shaking.translational, protocol, layers[*].shake",
       "Either shaking flag on: protocol 'dense' and every layer shake = 'both' (Particula shakes "
       "for the whole run, during deposition and waits).", ("Shake Transversly",)),
    _E("Shake Rotationally", "shaking", "shaking.rotational", "As Shake Transversely."),
    _E("Stabilize Camera", "shaking", "-", "Display only."),
    _E("Shaking Fraction", "shaking", "shaking.amplitude",
       "Displacement per shake as a fraction of the container size, clamped to [0, 0.1] as Particula does.",
       ("Shaking Fracton",)),
    _E("Shaking Rotation Fraction", "shaking", "shaking.rotation",
       "pi x fraction rad (Particula turns up to 180 deg x fraction about each axis), fraction clamped to "
       "[0, 0.1].", ("Shaking Roation Fraction",)),
    # folders
    _E("Project Folder Path", "folders", "(size.path)",
       "Relative to the parameter file's folder (then its parent: Particula's executable layout)."),
    _E("PDF Folder Name", "folders", "(size.path)", "PDF file = <project>/<PDF folder>/<PDF>.txt."),
    _E("Save Folder Name", "folders", "-", "Outputs go where the CLI's --out says."),
    _E("Create New Folder Automatically", "folders", "-", "As Save Folder Name."),
    _E("Override Output Folder", "folders", "-", "As Save Folder Name."),
    # particle groups
    _E("Use Volume Proportion", "particle groups", "proportions_by",
       "True -> 'volume' for bed and group proportions. Particula also reads the PDF weights as volume "
       "fractions, which the spec cannot express yet (noted)."),
    _E("Grain Count Goal", "particle groups", "grain_count",
       "Unchanged (split with largest remainders; Particula rounds each bed and group on its own)."),
    _E("Number of Beds", "particle groups", "layers", "Beds 1..N become layers in order."),
    # beds
    _E("Bed {b} Name", "bed", "layers[b].name", "Unchanged."),
    _E("Bed {b} Proportion", "bed", "layers[b].proportion", "Unchanged; a bed of proportion 0 is dropped."),
    _E("Bed {b} Wait After Deposition", "bed", "layers[b].rest_time",
       "Seconds x sqrt(length_scale) (Froude time scaling)."),
    _E("Bed {b} Cement After Deposition", "bed", "layers[b].cement",
       "Unchanged (with Disappear also on, disappear wins)."),
    _E("Bed {b} Disappear After Deposition", "bed", "layers[b].disappear", "Unchanged."),
    _E("Bed {b} Number of Grains", "bed", "layers[b].groups", "Grain groups 1..M of the bed."),
    # grain groups
    _E("Bed {b} Grain {g} Name", "grain", "groups[g].name", "Unchanged."),
    _E("Bed {b} Grain {g} Type", "grain", "groups[g].shape.kind",
       "Sphere -> 'sphere' ('ellipsoid' when Scale != [1 1 1]), Realistic -> 'perlin', Cube -> 'box', "
       "DeformedCube -> 'deformed_cube'."),
    _E("Bed {b} Grain {g} Parameters", "grain", "groups[g].shape.*",
       "Realistic and DeformedCube only (Particula ignores it otherwise): Amplitude, Frequency, Lacunarity, "
       "OctaveCount, Persistence -> amplitude, frequency, lacunarity, octaves, persistence; ResizeType "
       "ByVolume / ByRadiusIn / ByRadiusOut -> sizing 'volume' / 'inside_sphere' / 'contains_sphere'. "
       "A range [a b] (drawn per grain in Particula) becomes its midpoint and Seed is ignored (noted)."),
    _E("Bed {b} Grain {g} PDF", "grain", "groups[g].size (kind 'table', path)",
       "<project>/<PDF folder>/<PDF>.txt; listed sizes are drawn as discrete values, as Particula does."),
    _E("Bed {b} Grain {g} PDF Multiplier", "grain", "groups[g].size.multiplier",
       "x length_scale x shape factor (1, or the factor making our sizing match Particula's volume: "
       "(6/pi)^(1/3) for cubes, times (sx sy sz)^(1/3) for a non-unit Scale)."),
    _E("Bed {b} Grain {g} PDF Offset", "grain", "groups[g].size.offset", "As PDF Multiplier."),
    _E("Bed {b} Grain {g} Density", "grain", "groups[g].density", "kg/m^3, unchanged."),
    _E("Bed {b} Grain {g} Exact Vertical Creation", "grain", "-",
       "Release heights come from solver.drop_height; noted when True (Particula 1.12-1.13 read this key "
       "and Disappear At Bottom swapped)."),
    _E("Bed {b} Grain {g} Disappear At Bottom", "grain", "-", "No equivalent; noted when True."),
    _E("Bed {b} Grain {g} Proportion", "grain", "groups[g].proportion",
       "Unchanged; a group of proportion 0 is dropped."),
    _E("Bed {b} Grain {g} Deposition Type", "grain", "groups[g].grading",
       "Random / FiningUpward / CoarseningUpward -> 'random' / 'fining_upward' / 'coarsening_upward'."),
    _E("Bed {b} Grain {g} Dynamic Friction", "grain", "groups[g].friction", "Unchanged."),
    _E("Bed {b} Grain {g} Static Friction", "grain", "-", "As Container Static Friction."),
    _E("Bed {b} Grain {g} Bounciness", "grain", "groups[g].restitution",
       f"Unchanged, clamped to <= {MAX_RESTITUTION} (noted)."),
    _E("Bed {b} Grain {g} Friction Combine", "grain", "-",
       "PhysX combine mode; MuJoCo takes the larger of two geoms' frictions (noted when grain and wall differ)."),
    _E("Bed {b} Grain {g} Bounce Combine", "grain", "-", "PhysX combine mode; not transferred."),
    _E("Bed {b} Grain {g} Color Type", "grain", "-", "Display only."),
    _E("Bed {b} Grain {g} Base Color", "grain", "-", "Display only."),
    _E("Bed {b} Grain {g} Secondary Color", "grain", "-", "Display only."),
    _E("Bed {b} Grain {g} Scale", "grain", "groups[g].shape (semi_axes, box_ratios)",
       "[x y z] -> (x, z, y) ratios for Sphere (ellipsoid) and Cube (box); Realistic/DeformedCube cannot be "
       "stretched: equal-volume isotropic grains (noted)."),
    # deposition and saving
    _E("Automatic Deposition", "deposition", "-", "We always deposit automatically (False waits for key presses)."),
    _E("Deposition Rate Per Sec", "deposition", "solver.deposition_rate",
       "Grains per second / sqrt(length_scale) (Froude time scaling)."),
    _E("Save Rock Automatically", "saving", "-", "Outputs are chosen by the CLI."),
    _E("Save Data File", "saving", "-", "Results.dat: particula_mj.io.particula.write_results_dat."),
    _E("Save Rock File", "saving", "-", "Meshes: particula_mj.io.meshes."),
    _E("Save Grains File", "saving", "-", "As Save Rock File."),
    _E("Exit Automatically", "saving", "-", "Runs always end when the pack is built."),
)
del _E

_PATTERNS = [(entry, entry.pattern()) for entry in MAPPING]
_SPELLING = {alias: entry.key for entry in MAPPING for alias in entry.aliases}


def mapping_markdown() -> str:
    """:data:`MAPPING` as a Markdown table (the one in docs/particula.md)."""
    rows = ["| Particula parameter | maps to | how / why |", "|---|---|---|"]
    for e in MAPPING:
        key = e.key + "".join(f" (also '{a}')" for a in e.aliases)
        rows.append(f"| {key} | {e.target} | {e.rule} |")
    return "\n".join(rows) + "\n"


__all__ = ["LENGTH_SCALE", "MAX_SHAKE_FREQUENCY", "MAX_RESTITUTION", "MappingEntry", "MAPPING", "mapping_markdown"]
