"""particula_mj: digital grain packs poured, shaken and pressed with MuJoCo."""

__version__ = "0.1.0"
