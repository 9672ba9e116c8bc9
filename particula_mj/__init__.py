"""particula_mj: digital grain packs poured, shaken and pressed with MuJoCo.

The two nouns: :class:`PackSpec` (what to build) and :class:`Pack` (what was built).

    >>> import particula_mj as pmj
    >>> spec = pmj.load_spec("assets/default.toml")      # or pmj.PackSpec(...)
    >>> pack = pmj.build_pack(spec)
    >>> pack.save("pack.h5"); pmj.Pack.load("pack.h5")

The public names are loaded on first use (PEP 562): importing the package or one of its
submodules loads no MuJoCo until a simulation is asked for.
"""

from ._lazy import lazy_exports

__version__ = "0.1.0"

_EXPORTS = {
    **dict.fromkeys(("ConvexPart", "Grain"), ".grains.grain"),
    **dict.fromkeys(("Pack", "Contacts", "ContainerGeometry", "LidState"), ".pack"),
    **dict.fromkeys(("PackSpec", "GrainShape", "SizeDistribution", "GrainGroup", "Layer", "Container", "Shaking",
                     "Lid", "SolverSettings"), ".spec"),
    **dict.fromkeys(("SpecError", "RunFailed"), ".errors"),
    "load_spec": ".spec:load", "dump_spec": ".spec:dump",
    "build_pack": ".sim.protocol",
}
__getattr__, _dir = lazy_exports(__name__, _EXPORTS)


def __dir__() -> list[str]:
    return sorted([*_dir(), "__version__", "default_spec"])


def default_spec():
    """The built-in default pack spec (assets/default.toml), a :class:`PackSpec`."""
    from importlib.resources import files

    from .spec import load

    return load(files("particula_mj.assets").joinpath("default.toml"))


__all__ = ["__version__", *_EXPORTS, "default_spec"]
