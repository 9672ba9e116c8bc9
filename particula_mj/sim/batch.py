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
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from ..analysis.summary import Summary, summarize
from ..spec import PackSpec, SpecError, parse_value

BACKENDS = ("cpu", "dask", "mjx")
METRICS = ("porosity_bulk", "porosity_interior", "coordination_mean", "max_penetration_over_d", "wall_time")


def realization_seed(seed: int, k: int) -> int:
    """Seed of realization ``k`` of a spec seeded ``seed``."""
    return int(np.random.SeedSequence([seed, k]).generate_state(1, dtype=np.uint32)[0])


def build_one(spec: PackSpec, out_dir: str | None = None, wall_band: float | None = None) -> Summary:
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


def _realization_bar(total: int, progress: bool | str, backend: str):
    """A tqdm bar over finished realizations (ETA from the rate so far), or None."""
    from .settle import show_progress

    if not show_progress(progress):
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="pack", desc=f"realizations ({backend})", file=sys.stderr, smoothing=0)


def _gather_in_order(futures: list, completed, bar) -> list:
    """Results of ``futures`` in input order, ticking ``bar`` as each one finishes."""
    for future in completed(futures):
        future.result()  # raises the first failure as soon as it is known
        if bar is not None:
            bar.update(1)
    return [f.result() for f in futures]


def run_specs(specs: Sequence[PackSpec], backend: str = "cpu", workers: int | None = None,
              scheduler: str | None = None, out_dir: str | None = None,
              wall_band: float | None = None, progress: bool | str = False) -> list[Summary]:
    """Build every spec on a backend; results in input order.

    Args:
        specs: the packs to build.
        backend: 'cpu' (process pool), 'dask' (dask.distributed) or 'mjx' (GPU batches).
        workers: processes (cpu) or LocalCluster workers (dask); default: CPU count.
        scheduler: dask scheduler address; default: a LocalCluster on this machine.
        out_dir: folder to write the packs to (None: not written).
        wall_band: interior band for the summaries, mean diameters (None: adapted to each pack).
        progress: a bar of finished realizations with an ETA on stderr (cpu and dask): True
            on a terminal only, 'always' also into a pipe or file.
    """
    if backend not in BACKENDS:
        raise SpecError("backend", backend, "must be one of " + ", ".join(BACKENDS))
    if out_dir:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
    workers = workers or os.cpu_count() or 1
    bar = _realization_bar(len(specs), progress, backend) if backend != "mjx" else None
    try:
        if backend == "cpu":
            if workers == 1 or len(specs) == 1:
                out = []
                for s in specs:
                    out.append(build_one(s, out_dir, wall_band))
                    if bar is not None:
                        bar.update(1)
                return out
            import multiprocessing as mp
            from concurrent.futures import ProcessPoolExecutor, as_completed

            with ProcessPoolExecutor(max_workers=min(workers, len(specs)), mp_context=mp.get_context("spawn")) as ex:
                futures = [ex.submit(build_one, s, out_dir, wall_band) for s in specs]
                try:
                    return _gather_in_order(futures, as_completed, bar)
                except BaseException:
                    ex.shutdown(wait=True, cancel_futures=True)  # no new realization after a failure
                    raise
        if backend == "dask":
            from dask.distributed import Client, LocalCluster, as_completed

            cluster = None
            if scheduler is None:
                cluster = LocalCluster(n_workers=min(workers, len(specs)), threads_per_worker=1, processes=True,
                                       dashboard_address=None)
            client = Client(scheduler or cluster)
            try:
                futures = client.map(build_one, specs, [out_dir] * len(specs), [wall_band] * len(specs), pure=False)
                return _gather_in_order(futures, as_completed, bar)
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
    finally:
        if bar is not None:
            bar.close()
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

    def to_dataframe(self, per_realization: bool = False):
        """The sweep as a pandas DataFrame.

        Args:
            per_realization: one row per (value, realization) with its seed and every metric;
                default one row per value with ``<metric>_mean``, ``_std``, ``_ci95`` (95 %
                Student-t half-width) and ``_n`` (finite realizations).

        Returns:
            The DataFrame; its first column is named after the swept parameter and holds the
            values as numbers where they are numbers.
        """
        import pandas as pd

        if per_realization:
            n_values, n_real = self.seeds.shape
            df = pd.DataFrame({
                self.parameter: np.repeat(np.array(self.values, dtype=object), n_real),
                "realization": np.tile(np.arange(n_real), n_values),
                "seed": self.seeds.ravel(),
                **{m: x.ravel() for m, x in self.raw.items()},
            })
        else:
            cols: dict[str, Any] = {self.parameter: list(self.values)}
            for m in self.raw:
                for k, v in self.stats(m).items():
                    cols[f"{m}_{'ci95' if k == 'ci95' else k}"] = v
            df = pd.DataFrame(cols)
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.values):
            df[self.parameter] = pd.to_numeric(df[self.parameter])
        return df

    def format(self) -> str:
        """A printable table of the porosity and coordination summaries: mean +- the 95 %
        confidence half-width of the mean (Student t over the realizations); 'n/a' where no
        realization has a value, with the reason below the table."""
        head = f"{self.parameter:>28}  {'bulk porosity':>22}  {'interior porosity':>22}  {'coordination':>18}"
        lines = ["mean +- 95 % CI half-width over the realizations", head]
        for row in self.to_rows():
            def cell(m, w):
                mean, half = row[m + "_mean"], row[m + "_ci95"]
                if not math.isfinite(mean):
                    return "n/a".rjust(w)
                return (f"{mean:.4f} +- {half:.4f}" if math.isfinite(half) else f"{mean:.4f} (one value)").rjust(w)
            lines.append(f"{str(row['value']):>28}  {cell('porosity_bulk', 22)}  {cell('porosity_interior', 22)}  "
                         f"{cell('coordination_mean', 18)}")
        notes = sorted({n for n in self.meta.get("interior_notes", []) if n})
        lines += [f"interior porosity n/a: {n}" for n in notes]
        bands = [b for b in self.meta.get("wall_bands", []) if b is not None and math.isfinite(b)]
        if bands:
            lines.append(f"interior wall band: {min(bands):.2f}-{max(bands):.2f} mean diameters")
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
    values = tuple(parse_value(v) if isinstance(v, str) else v for v in values)  # "0.3" -> 0.3
    grid = [[s.with_value(parameter, _toml(v) if isinstance(v, str) else v) for s in realization_specs(spec, realizations)]
            for v in values]
    t = time.perf_counter()
    flat = run_specs([s for row in grid for s in row], backend, **kwargs)
    raw = {m: np.array([getattr(s, m) for s in flat], float).reshape(len(values), realizations) for m in METRICS}
    seeds = np.array([s.seed for s in flat]).reshape(len(values), realizations)
    meta = {"backend": backend, "wall_time": time.perf_counter() - t, "grain_count": spec.grain_count,
            "paths": [s.path for s in flat], "base_seed": spec.seed,
            "wall_bands": [s.wall_band for s in flat], "interior_notes": [s.interior_note for s in flat]}
    return SweepTable(parameter, tuple(_number(v) for v in values), raw, seeds, meta)


def _number(v):
    """A sweep value as a number where it is one (the CLI passes TOML value strings)."""
    if isinstance(v, str):
        import tomllib

        try:
            parsed = tomllib.loads(f"v = {v}")["v"]
        except tomllib.TOMLDecodeError:
            return v
        return parsed if isinstance(parsed, (int, float)) and not isinstance(parsed, bool) else v
    return v


def _toml(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f'"{v}"'
    return repr(v)
