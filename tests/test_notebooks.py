"""The example notebooks run end to end at their CI size and write their figures.

Each notebook is executed with nbclient (kernel python3) in a temporary folder, with the
parameter cell as committed (``FULL = False``). The committed notebooks must be what
notebooks/make_notebooks.py generates, without outputs.
"""

import importlib.util
import time
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
CELL_TIMEOUT = 1200  # s; a CI-size notebook takes a few minutes on 2 idle cores, 420 s timed out under load


def _maker():
    spec = importlib.util.spec_from_file_location("make_notebooks", NOTEBOOKS / "make_notebooks.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


MAKER = _maker()


def test_committed_notebooks_match_the_generator_and_have_no_outputs():
    assert sorted(p.name for p in NOTEBOOKS.glob("*.ipynb")) == sorted(MAKER.NOTEBOOKS)
    for name, cells in MAKER.NOTEBOOKS.items():
        nb = nbformat.read(NOTEBOOKS / name, as_version=4)
        want = MAKER.build(cells)
        assert [c.source for c in nb.cells] == [c.source for c in want.cells], \
            f"{name} is stale: run python notebooks/make_notebooks.py"
        for cell in nb.cells:
            if cell.cell_type == "code":
                assert cell.outputs == [] and cell.execution_count is None, f"{name} was committed with outputs"
        first_code = next(c for c in nb.cells if c.cell_type == "code")
        assert "FULL = False" in first_code.source, f"{name}: the first code cell must set FULL = False"


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(MAKER.NOTEBOOKS))
def test_notebook_runs_and_writes_its_figures(name, tmp_path):
    nb = nbformat.read(NOTEBOOKS / name, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    t = time.perf_counter()
    client.execute()                       # raises CellExecutionError on the first failing cell
    wall = time.perf_counter() - t
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert not errors
    for fig in MAKER.FIGURES[name]:
        path = tmp_path / "figures" / fig
        assert path.is_file() and path.stat().st_size > 5000, f"{name} did not write figures/{fig}"
    print(f"{name}: {wall:.0f} s")
