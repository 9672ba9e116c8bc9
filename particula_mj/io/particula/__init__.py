"""Particula's files, read and written in one place.

* :mod:`.parameters`: ``Parameters.txt`` (+ its PDF folder) -> PackSpec (:func:`read_parameters`),
  or a converted TOML spec (:func:`convert`);
* :mod:`.mapping`: every Particula parameter and what becomes of it (:data:`MAPPING`);
* :mod:`.results`: a pack -> Particula's ``Results.dat`` and back (:func:`write_results_dat`,
  :func:`read_results_dat`).

The names below load on first use.
"""

from ..._lazy import lazy_exports

_EXPORTS = {
    **dict.fromkeys(("read_parameters", "convert"), ".parameters"),
    **dict.fromkeys(("LENGTH_SCALE", "MAX_SHAKE_FREQUENCY", "MAX_RESTITUTION", "MappingEntry", "MAPPING",
                     "mapping_markdown"), ".mapping"),
    **dict.fromkeys(("COLUMNS", "EXTENDED_COLUMNS", "particula_euler", "quaternion_from_particula_euler",
                     "results_table", "write_results_dat", "read_results_dat"), ".results"),
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
__all__ = list(_EXPORTS)
