"""particula_mj: digital grain packs poured, shaken and pressed with MuJoCo.

The two nouns: :class:`PackSpec` (what to build) and :class:`Pack` (what was built).

    >>> import particula_mj as pmj
    >>> spec = pmj.load_spec("assets/default.toml")      # or pmj.PackSpec(...)
    >>> pack = pmj.build_pack(spec)
    >>> pack.save("pack.h5"); pmj.Pack.load("pack.h5")
"""

__version__ = "0.1.0"

from .grains.grain import ConvexPart, Grain
from .pack import Contacts, ContainerGeometry, LidState, Pack
from .spec import (Container, GrainGroup, GrainShape, Layer, Lid, PackSpec, Shaking, SizeDistribution,
                   SolverSettings, SpecError)
from .spec import dump as dump_spec
from .spec import load as load_spec
from .sim.protocol import build_pack


def default_spec() -> PackSpec:
    """The built-in default pack spec (assets/default.toml)."""
    from importlib.resources import files

    return load_spec(files("particula_mj.assets").joinpath("default.toml"))


__all__ = [
    "__version__", "Grain", "ConvexPart", "Pack", "Contacts", "ContainerGeometry", "LidState",
    "PackSpec", "GrainShape", "SizeDistribution", "GrainGroup", "Layer", "Container", "Shaking", "Lid",
    "SolverSettings", "SpecError", "load_spec", "dump_spec", "build_pack", "default_spec",
]
