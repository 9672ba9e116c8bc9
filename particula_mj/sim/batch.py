"""Many stochastic packs: realizations and parameter sweeps with error bars.

A realization differs from its siblings only by its random streams: realization ``k`` of a
spec with seed ``s`` is the same spec with seed ``SeedSequence([s, k])`` (so realization 0 is
not the spec itself, and adding realizations never changes earlier ones).

Backends:

* ``cpu``: a process pool on this machine (one pack per process; MuJoCo is deterministic, so
  a pack depends only on its spec, not on the worker that built it);
* ``dask``: one task per realization on a ``dask.distributed`` cluster (a LocalCluster by
  default, or any scheduler address), gathered into the same table;
* ``mjx``: see :mod:`particula_mj.sim.mjx` (GPU batches of one model structure).

Each realization returns a :class:`~particula_mj.analysis.summary.Summary` (small,
picklable); packs can be written to a folder on the side.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from ..analysis.summary import Summary, summarize
from ..spec import PackSpec, SpecError

BACKENDS = ("cpu", "dask", "mjx")
METRICS = ("porosity_bulk", "porosity_interior", "coordination_mean", "max_penetration_over_d", "wall_time")


def realization_seed(seed: int, k: int) -> int:
    """Seed of realization ``k`` of a spec seeded ``seed``."""
    return int(np.random.SeedSequence([seed, k]).generate_state(1, dtype=np.uint32)[0])


def build_one(spec: PackSpec, out_dir: str | None = None, wall_band: float = 4.0) -> Summary:
    """Build, summarise and optionally save one pack (runs in a worker)."""
    from .protocol import build_pack

    t = time.perf_counter()
    pack = build_pack(spec)
    wall = time.perf_counter() - t
    path = ""
    if out_dir:
        path = str(Path(out_dir) / f"{spec.name}_seed{spec.seed}.h5")
        pack.save(path)
    return summarize(pack, wall, wall_band, path)


def realization_specs(spec: PackSpec, n: int) -> list[PackSpec]:
    """The ``n`` specs of the realizations of ``spec``."""
    if not isinstance(n, int) or n < 1:
        raise SpecError("realizations", n, "must be an integer >= 1")
    return [spec.with_value("seed", realization_seed(spec.seed, k)) for k in range(n)]


def run_specs(specs: Sequence[PackSpec], backend: str = "cpu", workers: int | None = None,
              scheduler: str | None = None, out_dir: str | None = None, wall_band: float = 4.0) -> list[Summary]:
    """Build every spec on a backend; results in input order.

    Args:
        specs: the packs to build.
        backend: 'cpu' (process pool), 'dask' (dask.distributed) or 'mjx' (GPU batches).
        workers: processes (cpu) or LocalCluster workers (dask); default: CPU count.
        scheduler: dask scheduler address; default: a LocalCluster on this machine.
        out_dir: folder to write the packs to (None: not written).
        wall_band: interior band for the summaries, mean diameters.
    """
    if backend not in BACKENDS:
        raise SpecError("backend", backend, "must be one of " + ", ".join(BACKENDS))
    if out_dir:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
    workers = workers or os.cpu_count() or 1
    if backend == "cpu":
        if workers == 1 or len(specs) == 1:
            return [build_one(s, out_dir, wall_band) for s in specs]
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(max_workers=min(workers, len(specs)), mp_context=mp.get_context("spawn")) as ex:
            return list(ex.map(build_one, specs, [out_dir] * len(specs), [wall_band] * len(specs)))
    if backend == "dask":
        from dask.distributed import Client, LocalCluster

        cluster = None
        if scheduler is None:
            cluster = LocalCluster(n_workers=min(workers, len(specs)), threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        client = Client(scheduler or cluster)
        try:
            futures = client.map(build_one, specs, [out_dir] * len(specs), [wall_band] * len(specs), pure=False)
            return client.gather(futures)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    from .mjx.pour import run_specs_mjx  # noqa: PLC0415  (GPU path, optional)

    return run_specs_mjx(specs, out_dir=out_dir, wall_band=wall_band)


def realizations(spec: PackSpec, n: int, backend: str = "cpu", **kwargs) -> list[Summary]:
    """Build ``n`` realizations of ``spec`` (see :func:`run_specs` for the keywords)."""
    return run_specs(realization_specs(spec, n), backend, **kwargs)


@dataclass(frozen=True)
class SweepTable:
    """Summaries of a sweep over one spec field.

    Attributes:
        parameter: dotted spec path that was varied.
        values: (v,) the values.
        raw: metric -> (v, r) array, every realization's value.
        seeds: (v, r) realization seeds.
    """

    parameter: str
    values: tuple
    raw: dict[str, np.ndarray]
    seeds: np.ndarray
    meta: dict[str, Any] = field(default_factory=dict)

    def stats(self, metric: str) -> dict[str, np.ndarray]:
        """Per value: mean, std (ddof 1), 95% confidence half-width (Student t), n (finite)."""
        from scipy.stats import t

        x = self.raw[metric]
        n = np.isfinite(x).sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            mean = np.nanmean(np.where(n[:, None] > 0, x, 0.0), axis=1)
            mean[n == 0] = np.nan
            std = np.array([np.nanstd(row, ddof=1) if k > 1 else np.nan for row, k in zip(x, n)])
            half = np.array([t.ppf(0.975, k - 1) * s / math.sqrt(k) if k > 1 else np.nan for s, k in zip(std, n)])
        return {"mean": mean, "std": std, "ci95": half, "n": n}

    def to_rows(self) -> list[dict]:
        """One row per value with mean/std/ci95 of every metric."""
        rows = []
        for i, v in enumerate(self.values):
            row: dict[str, Any] = {"value": v}
            for m in self.raw:
                s = self.stats(m)
                row.update({f"{m}_mean": float(s["mean"][i]), f"{m}_std": float(s["std"][i]),
                            f"{m}_ci95": float(s["ci95"][i])})
            rows.append(row)
        return rows

    def format(self) -> str:
        """A printable table of the porosity and coordination summaries."""
        head = f"{self.parameter:>28}  {'bulk porosity':>22}  {'interior porosity':>22}  {'coordination':>18}"
        lines = [head]
        for row in self.to_rows():
            def cell(m, w):
                return f"{row[m + '_mean']:.4f} +- {row[m + '_ci95']:.4f}".rjust(w)
            lines.append(f"{str(row['value']):>28}  {cell('porosity_bulk', 22)}  {cell('porosity_interior', 22)}  "
                         f"{cell('coordination_mean', 18)}")
        return "\n".join(lines)

    def save(self, path: str | Path) -> Path:
        """Write to HDF5 atomically (datasets per metric, (v, r); attrs parameter, values)."""
        import h5py

        from ..io._atomic import atomic_path
        from ..io.hdf5 import to_json

        path = Path(path)
        with atomic_path(path) as tmp:
            with h5py.File(tmp, "w") as f:
                f.attrs["format"] = "particula_mj.sweep"
                f.attrs["parameter"] = self.parameter
                f.attrs["values"] = to_json(list(self.values))
                f.attrs["meta"] = to_json(self.meta)
                f.create_dataset("seeds", data=self.seeds)
                for m, x in self.raw.items():
                    f.create_dataset(f"raw/{m}", data=x)
                    for k, v in self.stats(m).items():
                        f.create_dataset(f"stats/{m}/{k}", data=v)
        return path

    @staticmethod
    def load(path: str | Path) -> "SweepTable":
        import json

        import h5py

        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != "particula_mj.sweep":
                raise ValueError(f"{str(path)!r} is not a particula_mj sweep file")
            raw = {m: f["raw"][m][()] for m in f["raw"]}
            return SweepTable(str(f.attrs["parameter"]), tuple(json.loads(f.attrs["values"])), raw,
                              f["seeds"][()], json.loads(f.attrs["meta"]))


def sweep(spec: PackSpec, parameter: str, values: Sequence, realizations: int = 3, backend: str = "cpu",
          **kwargs) -> SweepTable:
    """Vary one spec field over ``values`` with ``realizations`` packs each.

    Args:
        spec: the base spec.
        parameter: dotted path, e.g. 'layers.0.groups.0.shape.amplitude'.
        values: the values (numbers or TOML value strings).
        realizations: packs per value (same seeds for every value: paired comparisons).
        backend, **kwargs: see :func:`run_specs`.
    """
    if len(values) == 0:
        raise SpecError("values", values, "give at least one value")
    grid = [[s.with_value(parameter, v if isinstance(v, str) else _toml(v)) for s in realization_specs(spec, realizations)]
            for v in values]
    t = time.perf_counter()
    flat = run_specs([s for row in grid for s in row], backend, **kwargs)
    raw = {m: np.array([getattr(s, m) for s in flat], float).reshape(len(values), realizations) for m in METRICS}
    seeds = np.array([s.seed for s in flat]).reshape(len(values), realizations)
    meta = {"backend": backend, "wall_time": time.perf_counter() - t, "grain_count": spec.grain_count,
            "paths": [s.path for s in flat], "base_seed": spec.seed}
    return SweepTable(parameter, tuple(values), raw, seeds, meta)


def _toml(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f'"{v}"'
    return repr(v)
