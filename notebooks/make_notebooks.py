"""Write the example notebooks (without outputs) from the cell sources below.

Run ``python notebooks/make_notebooks.py`` after editing this file; the ``.ipynb`` files are
generated, so edit here and keep them diff-able. Each notebook starts with one parameter cell:
``FULL = False`` is the small size that CI executes (tests/test_notebooks.py), ``FULL = True``
the full study. Figures go to ``figures/`` and files to ``outputs/`` under the working folder.
"""

from __future__ import annotations

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = Path(__file__).resolve().parent

SETUP = '''\
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import particula_mj as pmj

FIGURES, OUTPUTS = Path("figures"), Path("outputs")
FIGURES.mkdir(exist_ok=True)
OUTPUTS.mkdir(exist_ok=True)'''


# -- getting started -------------------------------------------------------------------------

GETTING_STARTED = [
    ("md", """\
# Getting started: build, analyse and export one pack

This notebook goes through the whole pipeline from Python: a `PackSpec` (what to build) ->
`build_pack` (MuJoCo pours the grains) -> `analyze` (porosity, coordination) -> save / load
(HDF5) -> exports (meshes, voxel images) and a picture. The command line does the same:

```
particula-mj run spec.toml --out pack.h5
particula-mj analyze pack.h5
particula-mj export pack.h5 mesh --out pack.stl
particula-mj export pack.h5 voxels --out pack.npy --voxels-per-diameter 10
particula-mj render pack.h5 --out pack.png --color-by size
```"""),
    ("code", """\
# Parameters: FULL = False is the small size CI runs; True a pack of 1000 grains.
FULL = False
N_GRAINS = 1000 if FULL else 80"""),
    ("code", SETUP),
    ("md", """\
## 1. The spec

Specs are frozen dataclasses (or TOML files, `pmj.load_spec`). Here: irregular Perlin
grains with log-normal sizes (mean 1 cm), poured into a box whose size is chosen from the
grains' volume."""),
    ("code", """\
from particula_mj.spec import dumps

grains = pmj.GrainGroup(
    name="sand",
    shape=pmj.GrainShape(kind="perlin", amplitude=0.3, frequency=1.0, octaves=3, unique_shapes=16),
    size=pmj.SizeDistribution(kind="lognormal", mean=0.01, std=0.0025, min_diameter=0.005),
    friction=0.5, restitution=0.1, density=2650.0)
spec = pmj.PackSpec(
    name="getting_started", grain_count=N_GRAINS, seed=7, protocol="loose",
    layers=(pmj.Layer(name="bed", groups=(grains,), rest_time=0.2),),
    container=pmj.Container(kind="box", size=(1.0, 1.0, 1.5), auto_size=True))
print(dumps(spec))"""),
    ("md", "## 2. Build the pack (MuJoCo pours the grains, layer by layer, until they rest)"),
    ("code", """\
pack = pmj.build_pack(spec)
wall = pack.provenance["wall_time"]
print(f"{pack.n} grains, container {np.round(np.array(pack.container.size) * 100, 2)} cm, "
      f"built in {wall['total']:.1f} s")"""),
    ("md", """\
## 3. Analyse

`analyze` returns a plain dict: porosity of the whole container up to the top surface
(`bulk`) and of an interior box away from the walls (`interior`; absent when the pack is
too small for the wall band), profiles, coordination numbers, contact forces, fabric and shape
statistics."""),
    ("code", """\
from particula_mj.analysis import analyze

result = analyze(pack, voxels_per_diameter=10, n_offsets=4)
por = result["porosity"]
print("bulk porosity (mesh):", round(por["bulk"]["mesh"]["porosity"], 4))
print("bulk porosity (voxels):", round(por["bulk"]["voxel"]["porosity"], 4), "+-",
      round(por["bulk"]["voxel"]["uncertainty"], 4))
print("interior porosity:", None if por["interior"] is None else round(por["interior"]["mesh"]["porosity"], 4))
print("mean coordination:", round(result["coordination"]["mean"], 2), "over",
      result["coordination"]["n_grains"], "interior grains")
print("mean sphericity:", round(float(np.mean(pack.sphericity)), 4))"""),
    ("md", "## 4. Save and load (HDF5: grains, meshes, contacts, spec, MuJoCo model, provenance)"),
    ("code", """\
path = pack.save(OUTPUTS / "pack.h5")
back = pmj.Pack.load(path)
assert back.n == pack.n and np.allclose(back.position, pack.position)
print(path, f"{path.stat().st_size / 1e6:.2f} MB")"""),
    ("md", "## 5. Export meshes and a voxel image, draw a picture"),
    ("code", """\
from particula_mj.io.meshes import export_meshes
from particula_mj.io.voxels import export_voxels, load_voxels
from particula_mj.render import grain_colors, render_pack

print(export_meshes(pack, OUTPUTS / "pack.stl"))
print(export_voxels(pack, OUTPUTS / "pack_voxels.npy", voxels_per_diameter=8))
image = load_voxels(OUTPUTS / "pack_voxels.npy")
print("voxel image", image.shape, "voxel size", image.voxel_size, "m, porosity", round(image.porosity, 4))

fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
axes[0].imshow(render_pack(pack, color_by="size", width=560, height=420))
axes[0].set_title("the pack")
axes[0].axis("off")
_, legend = grain_colors(pack, "size")   # what the colours mean
fig.colorbar(plt.cm.ScalarMappable(plt.Normalize(legend["vmin"] * 100, legend["vmax"] * 100), "viridis"),
             ax=axes[0], shrink=0.8, label="equivalent diameter (cm)")
mid = image.shape[1] // 2
axes[1].imshow(image.pore[:, mid, :].T, origin="lower", cmap="gray",
               extent=[0, image.shape[0] * image.voxel_size * 100, 0, image.shape[2] * image.voxel_size * 100])
axes[1].set_title("vertical voxel slice (white = pore)")
axes[1].set_xlabel("x (cm)")
axes[1].set_ylabel("z (cm)")
fig.tight_layout()
fig.savefig(FIGURES / "getting_started.png", dpi=110)
plt.show()"""),
]


# -- grain shapes ----------------------------------------------------------------------------

GRAIN_SHAPES = [
    ("md", """\
# Grain shapes: Perlin grains against amplitude (the paper's Figures 3 and 4)

A Perlin grain is an icosphere whose vertices move radially by `amplitude x fBm noise`, then
its convex hull (Al Ibrahim et al., 2019). The paper's shape settings: frequency 3, octaves 3,
lacunarity 0.5, persistence 0.5. We draw grains at several amplitudes coloured by their
per-vertex mean curvature, and plot Wadell sphericity and the mean curvature (normalised by
the equivalent radius, 1 for a sphere) against amplitude, over many random grains."""),
    ("code", """\
# Parameters: FULL = False is the small size CI runs; True: more grains per amplitude and a finer mesh.
FULL = False
N_AMPLITUDES = 11 if FULL else 6   # amplitudes evenly from 0 to 1
GRAINS_PER_AMPLITUDE = 50 if FULL else 6
SUBDIVISIONS = 4 if FULL else 3
NOISE = dict(frequency=3.0, octaves=3, lacunarity=0.5, persistence=0.5)"""),
    ("code", SETUP + "\n\nAMPLITUDES = np.round(np.linspace(0, 1, N_AMPLITUDES), 2)"),
    ("md", "## Gallery: grains coloured by mean curvature (Figure 3)"),
    ("code", """\
from matplotlib import colormaps
from matplotlib.colors import Normalize

from particula_mj.grains import grain_metrics, perlin_grain
from particula_mj.render import View, render_mesh

gallery = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
grains = [perlin_grain(amplitude=a, subdivisions=SUBDIVISIONS, seed=1, **NOISE) for a in gallery]
metrics = [grain_metrics(g) for g in grains]
# the full-resolution surface (surface_* metrics): the shape study is about it, not about the
# capped hull MuJoCo collides. Mean curvature x equivalent radius: 1 on a sphere
hn = [m.vertex_curvature * m.surface_equivalent_diameter / 2 for m in metrics]
norm = Normalize(0.0, float(np.percentile(np.concatenate(hn), 95)))
cmap = colormaps["magma"]
fig, axes = plt.subplots(1, len(gallery), figsize=(2.3 * len(gallery), 2.9))
for ax, g, h, a, m in zip(axes, grains, hn, gallery, metrics):
    ax.imshow(render_mesh(g.vertices, g.faces, vertex_colors=cmap(norm(h))[:, :3], width=260, height=260,
                          view=View(azimuth=30, elevation=-20), crease_angle=5.0))
    ax.set_title(f"amplitude {a:.1f}\\nsphericity {m.surface_sphericity:.3f}", fontsize=9)
    ax.axis("off")
fig.colorbar(plt.cm.ScalarMappable(norm, cmap), ax=axes, shrink=0.7, label="mean curvature x r_eq")
fig.savefig(FIGURES / "grain_gallery.png", dpi=110, bbox_inches="tight")
plt.show()"""),
    ("md", "## Sphericity and mean curvature against amplitude (Figure 4)"),
    ("code", """\
rows = []
for a in AMPLITUDES:
    for seed in range(GRAINS_PER_AMPLITUDE):
        m = grain_metrics(perlin_grain(amplitude=float(a), subdivisions=SUBDIVISIONS, seed=seed, **NOISE))
        rows.append((a, m.surface_sphericity, m.mean_curvature_normalized))
rows = np.array(rows)
stats = {k: np.array([[rows[rows[:, 0] == a, k].mean(), rows[rows[:, 0] == a, k].std(ddof=1)] for a in AMPLITUDES])
         for k in (1, 2)}
for a, s, h in zip(AMPLITUDES, stats[1], stats[2]):
    print(f"amplitude {a:.2f}: sphericity {s[0]:.4f} +- {s[1]:.4f}   mean curvature x r_eq {h[0]:.4f} +- {h[1]:.4f}")

fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
for ax, k, label in ((axes[0], 1, "Wadell sphericity"), (axes[1], 2, "mean curvature x equivalent radius")):
    ax.errorbar(AMPLITUDES, stats[k][:, 0], yerr=stats[k][:, 1], marker="o", capsize=3)
    ax.set_xlabel("Perlin amplitude")
    ax.set_ylabel(label)
    ax.grid(alpha=0.3)
axes[0].set_title(f"{GRAINS_PER_AMPLITUDE} grains per amplitude (mean +- std)")
fig.tight_layout()
fig.savefig(FIGURES / "shape_metrics.png", dpi=110)
plt.show()"""),
    ("md", """\
The paper reports sphericity falling monotonically with amplitude, and the mean curvature
first falling, then rising. The mean curvature here is the area-weighted mean of the
discrete (cotangent-Laplacian) vertex curvature of the hull mesh; how strongly it rises at
large amplitude depends on the mesh resolution (`SUBDIVISIONS`) and on how the curvature of
flat hull facets and sharp hull edges is averaged, so compare trends, not values."""),
]


# -- packing structure -----------------------------------------------------------------------

PACKING_STRUCTURE = [
    ("md", """\
# Packing structure: pictures, porosity profiles, coordination, ellipsoids

Loose (poured) and dense (poured, then shaken) packs of equal frictional spheres: a picture,
the vertical porosity profile and the profile against distance to the side walls (the wall
effect: porosity 1 at the wall, oscillating to the bulk value within ~4-5 diameters), and the
distribution of coordination numbers (docs/references.md: frictional loose ~4.5-5, jammed ~6).
Then the solid fraction of spheroid packs against aspect ratio (for frictionless jammed
ellipsoids it peaks near aspect ratio ~1.5; Donev et al. 2004, Science 303, 990)."""),
    ("code", """\
# Parameters: FULL = False is the small size CI runs; True the full study.
FULL = False
N_SPHERES = 2000 if FULL else 400
N_ELLIPSOIDS = 1000 if FULL else 50
ASPECT_RATIOS = [0.25, 0.4, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 3.0] if FULL else [0.5, 1.0, 2.0]
REALIZATIONS = 4 if FULL else 2
PROTOCOLS = ("loose", "dense")
VOXELS_PER_DIAMETER = 20 if FULL else 8"""),
    ("code", SETUP),
    ("code", """\
from particula_mj.analysis import analyze, coordination
from particula_mj.render import render_pack


def sphere_spec(n, protocol, seed=1, friction=0.5):
    group = pmj.GrainGroup(name="spheres", shape=pmj.GrainShape(kind="sphere"),
                           size=pmj.SizeDistribution(kind="constant", diameter=0.01),
                           friction=friction, restitution=0.1)
    return pmj.PackSpec(name=f"spheres_{protocol}", grain_count=n, seed=seed, protocol=protocol,
                        layers=(pmj.Layer(groups=(group,), rest_time=0.3),),
                        container=pmj.Container(kind="box", size=(1.0, 1.0, 1.2), auto_size=True, friction=0.5))


packs = {p: pmj.build_pack(sphere_spec(N_SPHERES, p)) for p in PROTOCOLS}
results = {p: analyze(pack, voxels_per_diameter=VOXELS_PER_DIAMETER, n_offsets=2) for p, pack in packs.items()}
for p, r in results.items():
    inner = r["porosity"]["interior"]
    print(f"{p:6s} bulk porosity {r['porosity']['bulk']['mesh']['porosity']:.4f}, interior "
          f"{'n/a (pack too small)' if inner is None else round(inner['mesh']['porosity'], 4)}, "
          f"mean coordination {r['coordination']['mean']:.2f} ({r['coordination']['n_grains']} grains)")"""),
    ("md", """\
## Pictures: the two packs cut open, interior grains coloured by their coordination number

The quarter of each pack facing the camera is left out (`render_pack(..., grains=mask)`);
grains next to the walls or the top surface, which the coordination statistics leave out,
are grey."""),
    ("code", """\
from particula_mj.render import colormap

Z_RANGE = (3, 9)
fig, axes = plt.subplots(1, len(packs), figsize=(5.2 * len(packs), 4.4))
for ax, (p, pack) in zip(np.atleast_1d(axes), packs.items()):
    z = np.array(coordination(pack)["per_grain"], float)          # -1: not an interior grain
    rgb = colormap(np.clip(z, *Z_RANGE), *Z_RANGE)
    rgb[z < 0] = 0.75
    x, y = pack.position[:, 0], pack.position[:, 1]
    ax.imshow(render_pack(pack, color_by=rgb, grains=~((x < 0) & (y < 0)), width=520, height=440, view="iso"))
    ax.set_title(f"{p} spheres")
    ax.axis("off")
fig.colorbar(plt.cm.ScalarMappable(plt.Normalize(*Z_RANGE), "viridis"), ax=axes, shrink=0.7,
             label="contacts per grain")
fig.savefig(FIGURES / "sphere_packs.png", dpi=110, bbox_inches="tight")
plt.show()"""),
    ("md", "## Porosity profiles: vertical, and against distance to the side walls"),
    ("code", """\
fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
for p, r in results.items():
    v, w = r["porosity"]["vertical"], r["porosity"]["wall"]
    axes[0].plot(v["porosity"], v["z_d"], label=p)
    axes[1].plot(w["distance_d"], w["porosity"], label=p)
axes[0].set_xlabel("porosity")
axes[0].set_ylabel("height / diameter")
axes[0].set_title("vertical profile")
axes[1].set_xlabel("distance to the side wall / diameter")
axes[1].set_ylabel("porosity")
axes[1].set_title("wall profile (interior heights)")
for ax in axes:
    ax.grid(alpha=0.3)
    ax.legend()
fig.tight_layout()
fig.savefig(FIGURES / "porosity_profiles.png", dpi=110)
plt.show()"""),
    ("md", "## Coordination number distribution (interior grains; rattlers have < 4 contacts)"),
    ("code", """\
fig, ax = plt.subplots(figsize=(5.5, 3.8))
width = 0.8 / len(results)
for k, (p, r) in enumerate(results.items()):
    dist = r["coordination"]["distribution"]
    count = np.array(dist["count"], float)
    if count.sum() > 0:
        ax.bar(np.array(dist["z"]) + (k - (len(results) - 1) / 2) * width, count / count.sum(), width=width,
               label=f"{p} (mean {r['coordination']['mean']:.2f})")
ax.set_xlabel("contacts per grain")
ax.set_ylabel("fraction of interior grains")
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(FIGURES / "coordination.png", dpi=110)
plt.show()"""),
    ("md", """\
## Spheroid packs: solid fraction against aspect ratio

Spheroids `c/a = aspect ratio` (a = b) of equal volume, poured with friction 0.5, with
several realizations per value (`sweep`): mean and 95% confidence interval. (Frictionless
spheroids close to aspect ratio 1 keep jittering with the default solver preset and do not
come to rest within `solver.max_layer_time`; frictionless spheres, or spheroids away from 1,
do.) Small packs have no
interior region away from the walls, so the CI size reports the bulk value (which includes
the wall layer and is lower)."""),
    ("code", """\
from particula_mj.sim.batch import sweep

group = pmj.GrainGroup(name="spheroids", shape=pmj.GrainShape(kind="ellipsoid", aspect_ratio=1.0),
                       size=pmj.SizeDistribution(kind="constant", diameter=0.01), friction=0.5, restitution=0.1)
base = pmj.PackSpec(name="spheroids", grain_count=N_ELLIPSOIDS, seed=3, protocol="loose",
                    layers=(pmj.Layer(groups=(group,), rest_time=0.3),),
                    container=pmj.Container(kind="box", size=(1.0, 1.0, 1.2), auto_size=True, friction=0.5))
table = sweep(base, "layers.0.groups.0.shape.aspect_ratio", ASPECT_RATIOS, realizations=REALIZATIONS)
table.save(OUTPUTS / "spheroid_sweep.h5")
metric = "porosity_interior" if np.isfinite(table.raw["porosity_interior"]).all() else "porosity_bulk"
st = table.stats(metric)
solid, ci = 1 - st["mean"], st["ci95"]
print(table.format())

fig, ax = plt.subplots(figsize=(5.5, 3.8))
ax.errorbar(ASPECT_RATIOS, solid, yerr=np.nan_to_num(ci), marker="o", capsize=3,
            label=f"{N_ELLIPSOIDS} spheroids, {metric.split('_')[1]} (mean, 95% CI)")
ax.set_xscale("log")
ax.set_xticks(ASPECT_RATIOS)
ax.set_xticklabels([f"{a:g}" for a in ASPECT_RATIOS])
ax.xaxis.set_minor_formatter(plt.NullFormatter())
ax.set_xlabel("aspect ratio c/a")
ax.set_ylabel("solid fraction")
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(FIGURES / "spheroid_solid_fraction.png", dpi=110)
plt.show()"""),
]


# -- porosity against Perlin amplitude -------------------------------------------------------

POROSITY_VS_AMPLITUDE = [
    ("md", """\
# Porosity against Perlin amplitude: the paper's headline study

Al Ibrahim et al. (2019) built dense (shaken), frictionless packs of 2500 Perlin grains and
found the porosity falling steeply as the grains become less spherical (amplitude 0 to 0.2),
then flattening: monodisperse ~0.36 at amplitude 0 to ~0.28 at 1.0, log-normal polydisperse
~0.32 to ~0.24 (docs/references.md). We repeat it with `sweep`: one spec field (the amplitude)
varied over values, several realizations each (different random streams, same seeds for every
amplitude), porosity mean and 95% confidence interval.

Paper settings: Perlin frequency 3, octaves 3, lacunarity 0.5, persistence 0.5; density
2650 kg/m^3; friction 0; restitution 0.1. The log-normal sizes follow the paper's example
table (`PDFLogNorm_mean_1_std_0.5`: mean 1, standard deviation 0.5, in units of the mean
diameter), truncated at 0.4 and 2.0 mean diameters here.

The full size takes hours on a laptop (2 x 11 x 5 packs of 2500 grains); run it with more
workers, `BACKEND = "dask"` on a cluster, or from the command line
(`particula-mj sweep spec.toml layers.0.groups.0.shape.amplitude 0 0.1 ... --realizations 5`).
The CI size (80 grains) only exercises the pipeline: its containers are a few grains wide,
so its porosity is the bulk value dominated by the walls and lies well above the paper's.

**Frictionless packs.** With the default solver preset, some frictionless log-normal packs
keep jittering (fastest grain ~0.01 m/s against a settle speed of ~0.004 m/s) and never count
as at rest, and one failed realization stops the whole sweep. The CI size therefore uses
friction 0.05, which settles within a few simulated seconds; the full size keeps the paper's
friction 0 and may need `SOLVER_PRESET = "accurate"` (settles, about ten times slower)."""),
    ("code", """\
# Parameters: FULL = False is the small size CI runs (minutes); True the paper's size (hours).
FULL = False
N_GRAINS = 2500 if FULL else 80
# CI size stops at 0.5: 80 frictionless log-normal grains at amplitude 1.0 can creep without
# coming to rest under the balanced preset (a known limit, see the stability work)
AMPLITUDES = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0] if FULL else [0.0, 0.5]
REALIZATIONS = 5 if FULL else 2
PROTOCOL = "dense" if FULL else "loose"  # dense: pour, then shake until the interior stops densifying
FRICTION = 0.0 if FULL else 0.05  # the paper's grains are frictionless (see the note above)
SOLVER_PRESET = "balanced"      # "accurate" if frictionless realizations fail to come to rest
WALL_BAND = 4.0                 # interior region: this many mean diameters from walls, floor and top
BACKEND, WORKERS = "cpu", None  # process pool on this machine; "dask" for a cluster"""),
    ("code", SETUP),
    ("md", """\
## At the paper's size, on one GPU

The study at full size: 2500 frictionless Perlin grains, dense (poured, then shaken
translationally and rotationally until the interior stops densifying), monodisperse and
log-normal, amplitudes 0-1, 8 realizations each, run by `benchmarks/gpu/dense_study.py --study`
on one GPU (backend 'mjx' semantics: MuJoCo Warp, all amplitudes of a size distribution in one
batch; docs/mjx.md). Its results are committed as `benchmarks/gpu/results/study.csv` (one row
a realization: interior porosity with a 2-diameter band, bulk porosity, coordination,
deepest contact, simulated time, status); this section only reads and plots them, once they
are there (benchmarks/RESULTS.md, "The headline study on one GPU", says how they are made and
what has been run). Run so far (one H200 each time, 2026-12-21, and the monodisperse 0.1 and
0.3 on 2026-12-24): amplitudes 0, 0.2, 0.4 and 1.0 of both kinds and 0.1, 0.3 and 0.6 of the
monodisperse one, 8 realizations each, and the monodisperse 0.8 on 2026-12-24 too; 95 of the 96
packs at rest (monodisperse within a 9 or 10 s cap, log-normal within 10 s). Every world of a batch has the
grains (shapes and, for the log-normal kind, sizes) of the batch's first seed, so the intervals
leave out the draw of the grain population (docs/validation.md). The log-normal kind ran again
with each world's own sizes and shapes (`dense_study.py --own-libraries`, amplitudes 0 to 1 in
steps of 0.2, 8 realizations each, all 48 at rest; one H100 on 2026-12-23 and one H200 each time
on 2026-12-24; `benchmarks/gpu/results/study_own_libraries.csv`, the dashed series). The dotted
series are the same studies on backend 'cpu' (`benchmarks/gpu/cpu_twin.py`: the GPU study's
seeds, each pack its own grains, the preset's solver cap; 4-6 packs an amplitude at every GPU
amplitude; `benchmarks/gpu/results/cpu_twin_*_2500_a*.jsonl`). The sections below run the sweep
itself on this machine's CPU."""),
    ("code", """\
import csv
import json

from scipy import stats

# the repository: above this folder, or where an editable install of the package lives
RESULTS = [p / "benchmarks" / "gpu" / "results"
           for p in (Path.cwd(), *Path.cwd().parents, Path(pmj.__file__).resolve().parents[1])]
found = [r / "study.csv" for r in RESULTS if (r / "study.csv").is_file()]
found_own = [r / "study_own_libraries.csv" for r in RESULTS if (r / "study_own_libraries.csv").is_file()]


# the CPU twins' files: every log-normal one; the monodisperse ones that curve_mono_2500.txt
# pairs (the others are variants: another rest window, another solver cap)
MONO_TWINS = ["cpu_twin_mono_2500_a0.jsonl", "cpu_twin_mono_2500_a0.1.jsonl", "cpu_twin_mono_2500_a0.2_quiet.jsonl",
              "cpu_twin_mono_2500_a0.3.jsonl", "cpu_twin_mono_2500_a0.4_cg50_quiet.jsonl",
              "cpu_twin_mono_2500_a0.6_quiet.jsonl", "cpu_twin_mono_2500_a0.8_quiet.jsonl",
              "cpu_twin_mono_2500_a1.0.jsonl"]


def twin_rows(results):
    # the packs at rest of the study's CPU twins at the preset's solver cap, each
    # (kind, amplitude, seed) once
    rows = {}
    paths = sorted(results.glob("cpu_twin_lognormal_2500_a*.jsonl")) + [results / f for f in MONO_TWINS]
    for path in filter(Path.is_file, paths):
        for r in map(json.loads, filter(str.strip, open(path))):
            if r.get("status") == "ok" and r.get("iterations") is None:
                rows.setdefault((r["kind"], r["amplitude"], r["seed"]), r)
    return list(rows.values())


PAPER_GPU = {"monodisperse": (0.36, 0.28), "lognormal": (0.32, 0.24)}  # amplitude 0 and 1.0 (docs/references.md)


def ci95(x):
    x = np.asarray(x, float)
    half = stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x)) if len(x) > 1 else np.nan
    return x.mean(), half


def series(rows, kind, label):
    # print one kind's rows amplitude by amplitude; return amplitudes, means and CI half-widths
    amps, means, cis = [], [], []
    for a in sorted({float(r["amplitude"]) for r in rows if r["kind"] == kind}):
        sel = [r for r in rows if r["kind"] == kind and float(r["amplitude"]) == a]
        ok = [r for r in sel if r["status"] == "ok" and r["porosity_interior"] not in ("", "nan")]
        if not ok:
            continue
        m, c = ci95([float(r["porosity_interior"]) for r in ok])
        b, bc = ci95([float(r["porosity_bulk"]) for r in ok])
        z, zc = ci95([float(r["coordination"]) for r in ok])
        print(f"{label:26s} {a:9.2f} {len(ok):3d}/{len(sel):<3d}  {m:.4f} +- {c:.4f}           "
              f"{b:.4f} +- {bc:.4f}  {z:.2f} +- {zc:.2f}")
        amps.append(a), means.append(m), cis.append(c)
    return amps, means, cis


def plot_study(rows, own_rows=(), cpu_rows=()):
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    print(f"{'size':26s} {'amplitude':>9s} {'ok/run':>7s}  interior porosity (95% CI)  bulk porosity     coordination")
    for kind, color in (("monodisperse", "tab:blue"), ("lognormal", "tab:orange")):
        amps, means, cis = series(rows, kind, kind)
        if amps:
            ax.errorbar(amps, means, yerr=np.nan_to_num(cis), marker="o", capsize=3, color=color,
                        label=f"{kind}: this package (2500 grains, mean and 95% CI)")
        ax.plot([0.0, 1.0], PAPER_GPU[kind], linestyle="none", marker="s", markersize=9, markerfacecolor="none",
                color=color, label=f"{kind}: Al Ibrahim et al. 2019 (2500 grains, one pack)")
    amps, means, cis = series(own_rows, "lognormal", "lognormal, own grains")
    if amps:                              # each world its own sizes and shapes; drawn a little to the right
        ax.errorbar(np.add(amps, 0.015), means, yerr=np.nan_to_num(cis), marker="D", capsize=3, color="tab:red",
                    linestyle="--", label="lognormal: this package, each world its own grains")
    for kind, color in (("lognormal", "tab:green"), ("monodisperse", "tab:purple")):
        amps, means, cis = series(cpu_rows, kind, f"{kind}, backend cpu")
        if amps:                          # backend 'cpu', the same seeds; drawn a little to the left
            ax.errorbar(np.subtract(amps, 0.015), means, yerr=np.nan_to_num(cis), marker="v", capsize=3,
                        color=color, linestyle=":", label=f"{kind}: this package on backend 'cpu', own grains")
    ax.set_xlabel("Perlin amplitude")
    ax.set_ylabel("interior porosity")
    ax.set_title("dense frictionless packs, 2500 grains (GPU study, CPU twins)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    fig.tight_layout()
    fig.savefig(FIGURES / "porosity_vs_amplitude_gpu.png", dpi=120, bbox_inches="tight")
    plt.show()


if found:
    plot_study(list(csv.DictReader(open(found[0]))), list(csv.DictReader(open(found_own[0]))) if found_own else [],
               twin_rows(found[0].parent))
else:
    print("benchmarks/gpu/results/study.csv is not there yet: the full-size GPU study has not been run "
          "(benchmarks/RESULTS.md, 'The headline study on one GPU', says what remains)")"""),
    ("md", """\
## The sweep on this machine

`sweep` over the amplitude with backend 'cpu' (or 'dask'), at the size the parameter cell
sets (the CI size by default)."""),
    ("code", """\
from particula_mj.sim.batch import sweep

D = 0.01  # mean diameter, m
SIZES = {
    "monodisperse": pmj.SizeDistribution(kind="constant", diameter=D),
    "log-normal": pmj.SizeDistribution(kind="lognormal", mean=D, std=0.5 * D, min_diameter=0.4 * D,
                                       max_diameter=2.0 * D),
}


def spec_for(size, name):
    shape = pmj.GrainShape(kind="perlin", amplitude=0.0, frequency=3.0, octaves=3, lacunarity=0.5,
                           persistence=0.5, subdivisions=3, unique_shapes=32)
    group = pmj.GrainGroup(name="grains", shape=shape, size=size, density=2650.0, friction=FRICTION,
                           restitution=0.1)
    return pmj.PackSpec(name=name, grain_count=N_GRAINS, seed=2019, protocol=PROTOCOL,
                        layers=(pmj.Layer(groups=(group,), rest_time=0.3),),
                        solver=pmj.SolverSettings(preset=SOLVER_PRESET),
                        container=pmj.Container(kind="box", size=(1.0, 1.0, 1.0), auto_size=True, friction=0.0))


tables = {}
for label, size in SIZES.items():
    spec = spec_for(size, label.replace("-", ""))
    tables[label] = sweep(spec, "layers.0.groups.0.shape.amplitude", AMPLITUDES, realizations=REALIZATIONS,
                          backend=BACKEND, workers=WORKERS, wall_band=WALL_BAND)
    tables[label].save(OUTPUTS / f"porosity_vs_amplitude_{label}.h5")
    print(label)
    print(tables[label].format())"""),
    ("code", """\
# interior porosity (away from walls, floor and top) where every pack has an interior region,
# else the bulk porosity of the whole container up to the top surface
metric = ("porosity_interior" if all(np.isfinite(t.raw["porosity_interior"]).all() for t in tables.values())
          else "porosity_bulk")
PAPER = {"monodisperse": (0.36, 0.28), "log-normal": (0.32, 0.24)}  # amplitude 0 and 1.0 (docs/references.md)

fig, ax = plt.subplots(figsize=(6.4, 5.2))
for (label, table), color in zip(tables.items(), ("tab:blue", "tab:orange")):
    st = table.stats(metric)
    ax.errorbar(table.values, st["mean"], yerr=np.nan_to_num(st["ci95"]), marker="o", capsize=3, color=color,
                label=f"{label}: this package ({N_GRAINS} grains, {REALIZATIONS} realizations, 95% CI)")
    ax.plot([0.0, 1.0], PAPER[label], linestyle="none", marker="s", markersize=9, markerfacecolor="none",
            color=color, label=f"{label}: Al Ibrahim et al. 2019 (2500 grains)")
ax.set_xlabel("Perlin amplitude")
ax.set_ylabel(metric.replace("_", " "))
ax.set_title(f"{PROTOCOL} packs, grain friction {FRICTION:g}")
ax.set_ylim(0.15, 0.6)  # 95% intervals from 2 realizations (CI size) are wide; they may leave the frame
ax.grid(alpha=0.3)
ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
fig.tight_layout()
fig.savefig(FIGURES / "porosity_vs_amplitude.png", dpi=120, bbox_inches="tight")
plt.show()"""),
    ("code", """\
rows = []
for label, table in tables.items():
    st = table.stats(metric)
    for a, m, c in zip(table.values, st["mean"], st["ci95"]):
        rows.append(f"{label:13s} amplitude {a:4.2f}: {metric} {m:.4f} +- {c:.4f}")
print("\\n".join(rows))
drop = {label: t.stats(metric)["mean"][0] - t.stats(metric)["mean"][-1] for label, t in tables.items()}
print("porosity drop from the smallest to the largest amplitude:", {k: round(float(v), 4) for k, v in drop.items()},
      "(paper: 0.08 for both)")"""),
]


NOTEBOOKS = {
    "getting_started.ipynb": GETTING_STARTED,
    "grain_shapes.ipynb": GRAIN_SHAPES,
    "packing_structure.ipynb": PACKING_STRUCTURE,
    "porosity_vs_perlin_amplitude.ipynb": POROSITY_VS_AMPLITUDE,
}

FIGURES = {
    "getting_started.ipynb": ["getting_started.png"],
    "grain_shapes.ipynb": ["grain_gallery.png", "shape_metrics.png"],
    "packing_structure.ipynb": ["sphere_packs.png", "porosity_profiles.png", "coordination.png",
                                "spheroid_solid_fraction.png"],
    "porosity_vs_perlin_amplitude.ipynb": ["porosity_vs_amplitude_gpu.png", "porosity_vs_amplitude.png"],
}
"""Figure files (under ``figures/``) each notebook writes; checked by tests/test_notebooks.py."""


def build(cells) -> nbformat.NotebookNode:
    nb = new_notebook(cells=[new_markdown_cell(src) if kind == "md" else new_code_cell(src) for kind, src in cells])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{i:02d}"
    return nb


def main() -> None:
    for name, cells in NOTEBOOKS.items():
        nbformat.write(build(cells), HERE / name)
        print(f"wrote {HERE / name}")


if __name__ == "__main__":
    main()
