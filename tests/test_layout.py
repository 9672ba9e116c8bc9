"""The package's layout: imports flow one way, light modules stay light, one way to fail, and
a spec with a seed always builds the same pack."""

from __future__ import annotations

import ast
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import particula_mj
from particula_mj import errors
from particula_mj import spec as S
from particula_mj.cli import main

PACKAGE = Path(particula_mj.__file__).resolve().parent
ROOT = PACKAGE.parent
ALLOWED_CIRCLES = [{"particula_mj.pack", "particula_mj.io.hdf5"}]
"""Import circles that may stay: Pack.save/load import io.hdf5 lazily, io.hdf5 builds Packs."""


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in PACKAGE.rglob("*.py")}


def _import_graph() -> dict[str, set[str]]:
    """Module -> package modules it imports anywhere in its code (lazy imports included)."""
    modules = _modules()
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        edges: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")
                    base = base[:len(base) - node.level + 1]
                    base = ".".join(base + ([node.module] if node.module else []))
                else:
                    base = node.module or ""
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names]
            else:
                continue
            edges |= {t for t in targets if t in modules and t != name}
        graph[name] = edges
    return graph


def _circles(graph: dict[str, set[str]]) -> list[set[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[set[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(comp)

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_import_graph_sees_known_edges():
    graph = _import_graph()
    assert "particula_mj.sim.settle" in graph["particula_mj.sim.compaction"]
    assert "particula_mj.io.hdf5" in graph["particula_mj.pack"]  # a lazy import inside a method
    assert "particula_mj.plan.population" in graph["particula_mj.scene.builder"]
    # and the circle finder finds a circle where there is one
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [{"a", "b", "c"}]


def test_no_import_circle_but_pack_and_hdf5():
    circles = _circles(_import_graph())
    assert [c for c in circles if c not in ALLOWED_CIRCLES] == []


def test_the_scene_imports_nothing_from_the_simulation():
    graph = _import_graph()
    bad = {m: sorted(t for t in ts if t.startswith("particula_mj.sim")) for m, ts in graph.items()
           if m.startswith("particula_mj.scene")}
    assert all(not v for v in bad.values()), bad


@pytest.mark.parametrize("folder", ["particula_mj", "benchmarks"])
def test_nothing_loads_a_module_by_its_file_path(folder):
    hits = []
    for path in (ROOT / folder).rglob("*.py"):
        text = path.read_text()
        for needle in ("spec_from_file_location", "module_from_spec", "SourceFileLoader", "sys.modules["):
            if needle in text:
                hits.append(f"{path.relative_to(ROOT)}: {needle}")
    assert hits == []


def _fresh_python(code: str) -> str:
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert res.returncode == 0, res.stderr
    return res.stdout.strip()


def test_spec_and_analysis_load_no_mujoco_or_jax():
    out = _fresh_python("import sys, particula_mj.spec, particula_mj.analysis; "
                        "print(sorted(m for m in ('mujoco', 'jax') if m in sys.modules))")
    assert out == "[]"


def test_the_mjx_device_side_needs_only_numpy_mujoco_and_jax():
    """benchmarks/realizations.py imports these on a GPU machine that may lack the package's
    other dependencies: blocked here, the imports and a toy scene still work."""
    blocked = ("scipy", "h5py", "coacd", "tqdm", "tomli_w", "trimesh")
    out = _fresh_python(
        "import sys\n"
        f"for m in {blocked!r}: sys.modules[m] = None\n"
        "from particula_mj.sim import mjx\n"
        "import particula_mj.sim.mjx.pour as pour\n"
        "m = mjx.toy_sphere_box([0.01] * 3)\n"
        "print(mjx.grain_layout(m).n, callable(pour.pour_until_rest), mjx.SimulationDiverged.__module__)")
    assert out == "3 True particula_mj.errors"


def test_the_package_names_load_on_first_use():
    out = _fresh_python("import sys, particula_mj as p; before = 'mujoco' in sys.modules; p.build_pack; "
                        "print(before, 'mujoco' in sys.modules, p.SpecError is p.spec.SpecError)")
    assert out == "False True True"
    with pytest.raises(AttributeError, match="no attribute 'nothing_here'"):
        particula_mj.nothing_here  # noqa: B018


def test_pyproject_lists_every_package():
    import tomllib

    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {_module_name(p) for p in PACKAGE.rglob("__init__.py")}
    assert found <= listed and listed - found == {"particula_mj.assets"}


def test_one_hierarchy_of_failures():
    assert issubclass(errors.SpecError, ValueError)
    for cls in (errors.LayerNotSettled, errors.SimulationDiverged, errors.BudgetOverflow, errors.ContainerFull):
        assert issubclass(cls, errors.RunFailed) and issubclass(cls, RuntimeError)
    from particula_mj.sim import cpu, deposit, mjx

    assert cpu.SimulationDiverged is mjx.SimulationDiverged is errors.SimulationDiverged
    assert deposit.ContainerFull is errors.ContainerFull and mjx.BudgetOverflow is errors.BudgetOverflow


# -- each backend's divergence: one line, exit 1 ----------------------------------------------

def _tiny_spec(**kw) -> S.PackSpec:
    base = dict(name="tiny", grain_count=7, seed=5, layers=(S.Layer(rest_time=0.05),),
                container=S.Container(size=(0.04, 0.04, 0.03), auto_size=False),
                solver=S.SolverSettings(max_layer_time=3.0))
    base.update(kw)
    return S.PackSpec(**base)


def _one_failed_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("particula-mj: failed: ") and "Traceback" not in err[0]
    return err[0]


def test_cpu_divergence_is_simulation_diverged_and_the_cli_exits_1(tmp_path, capsys):
    spec = _tiny_spec(solver=S.SolverSettings(timestep=0.05, max_layer_time=3.0))  # 50 ms steps: grains fly
    from particula_mj.sim.protocol import build_pack

    with pytest.raises(errors.SimulationDiverged):
        build_pack(spec)
    path = tmp_path / "diverge.toml"
    S.dump(spec, path)
    out = tmp_path / "pack.h5"
    assert main(["run", str(path), "--out", str(out), "--quiet"]) == 1
    assert "timestep" in _one_failed_line(capsys)
    assert list(tmp_path.iterdir()) == [path]  # no pack, no temporary file


def test_mjx_divergence_is_simulation_diverged_and_the_cli_exits_1(tmp_path, capsys, monkeypatch):
    """impl='jax' on the CPU (one JIT compile): a NaN in one world's staged state."""
    from particula_mj.sim.mjx import pour

    real = pour.stage_pour

    def poisoned(*args, **kwargs):
        st = real(*args, **kwargs)
        qpos = st.qpos.copy()
        qpos[0, 2] = np.nan
        return replace(st, qpos=qpos)

    monkeypatch.setattr(pour, "stage_pour", poisoned)
    path = tmp_path / "tiny.toml"
    S.dump(_tiny_spec(), path)
    out = tmp_path / "sweep.h5"
    code = main(["sweep", str(path), "seed", "1", "--realizations", "1", "--backend", "mjx", "--out", str(out),
                 "--quiet"])
    assert code == 1
    line = _one_failed_line(capsys)
    assert "NaN/inf" in line and "impl='jax'" in line
    assert list(tmp_path.iterdir()) == [path]


# -- the same spec and seed build the same pack ------------------------------------------------

def _dense_perlin(n: int) -> S.PackSpec:
    shape = S.GrainShape(kind="perlin", amplitude=0.3, frequency=3.0, octaves=3, lacunarity=0.5, persistence=0.5,
                         subdivisions=2, unique_shapes=4)
    group = S.GrainGroup(shape=shape, size=S.SizeDistribution(kind="constant", mean=0.01), friction=0.0)
    return S.PackSpec(name="dense_perlin", grain_count=n, seed=3, protocol="dense",
                      layers=(S.Layer(rest_time=0.1, groups=(group,)),),
                      container=S.Container(size=(1.0, 1.0, 1.5), friction=0.0),
                      shaking=S.Shaking(duration=0.3, plateau_window=0.1))


@pytest.mark.parametrize("make", [lambda: particula_mj.default_spec().with_value("grain_count", 60),
                                  lambda: _dense_perlin(40)], ids=["default_perlin", "dense_perlin"])
def test_the_same_spec_and_seed_build_bit_identical_packs(make):
    from particula_mj.sim.protocol import build_pack

    a, b = build_pack(make()), build_pack(make())
    for name in ("position", "quaternion", "scale", "shape_id"):
        x, y = np.asarray(getattr(a, name)), np.asarray(getattr(b, name))
        assert x.dtype == y.dtype and x.tobytes() == y.tobytes(), name
    assert a.contacts.pairs.tobytes() == b.contacts.pairs.tobytes()
    assert a.contacts.normal_force.tobytes() == b.contacts.normal_force.tobytes()


# -- container and region geometry live in one home each --------------------------------------

SHAPE_HOMES = {"particula_mj/container.py", "particula_mj/analysis/regions.py"}
"""Where a container's or a region's shape may be branched on: the container's geometry
(:mod:`particula_mj.container`) and the measurement Region's methods."""
GRAIN_KIND_BRANCHES = {
    # (module, comparison) -> how many: branches on a GRAIN's kind, a different concept
    ("particula_mj/analysis/porosity.py", "s.kind in ('ellipsoid', 'cylinder')"): 1,
    ("particula_mj/analysis/raster.py", "kind == 'box'"): 1,
    ("particula_mj/analysis/raster.py", "s.kind == 'cylinder'"): 2,
    ("particula_mj/analysis/raster.py", "s.kind == 'box'"): 1,  # a grain solid's support function
    ("particula_mj/analysis/raster.py", "s.kind in ('convex', 'box')"): 2,
    ("particula_mj/io/particula/parameters.py", "kind == 'box'"): 2,
    ("particula_mj/sim/mjx/toy.py", "walls == 'box'"): 1,  # the toy scene's wall geoms: planes or boxes
}
_SHAPE_WORDS = {"box", "cylinder"}


def _shape_branches(source: str) -> list[str]:
    """Comparisons with 'box' or 'cylinder' (alone or in a tuple), and is_round() calls, as text."""
    hits = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Compare):
            consts = [c for c in node.comparators if isinstance(c, ast.Constant)]
            consts += [e for c in node.comparators if isinstance(c, (ast.Tuple, ast.List, ast.Set)) for e in c.elts
                       if isinstance(e, ast.Constant)]
            if any(c.value in _SHAPE_WORDS for c in consts):
                hits.append(ast.unparse(node))
        elif isinstance(node, ast.Call) and isinstance(node.func, (ast.Name, ast.Attribute)):
            name = node.func.id if isinstance(node.func, ast.Name) else node.func.attr
            if name == "is_round":
                hits.append(ast.unparse(node))
    return hits


def test_the_shape_branch_finder_finds_branches():
    src = ("if pack.container.kind == 'cylinder':\n    pass\n"
           "ok = region.kind in ('box', 'cylinder')\n"
           "r = is_round(c)\n"
           "x = s.kind == 'sphere'\n")
    assert _shape_branches(src) == ["pack.container.kind == 'cylinder'", "region.kind in ('box', 'cylinder')",
                                    "is_round(c)"]


def test_no_container_or_region_shape_branch_outside_its_home():
    """Every branch on 'box'/'cylinder' outside container.py and analysis/regions.py (and the
    grain factory, grains/) is a known branch on a grain's kind."""
    from collections import Counter

    found: Counter = Counter()
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel in SHAPE_HOMES or rel.startswith("particula_mj/grains/"):
            continue
        for text in _shape_branches(path.read_text()):
            found[(rel, text)] += 1
    assert dict(found) == GRAIN_KIND_BRANCHES
