"""Burial freezing: the local-surface depth, and frozen grains' poses and contacts in the output."""

import numpy as np
import pytest

from particula_mj import spec as S
from particula_mj.pack import ContainerGeometry
from particula_mj.plan.presets import available_cores, resolve_solver
from particula_mj.sim import cpu
from particula_mj.sim.burial import local_depth
from particula_mj.sim.protocol import build_pack


def test_local_depth_is_the_depth_under_the_lowest_neighbouring_surface():
    """A 4 x 4 cell box of grains with tops at 0.05 m, one cell (0, 0) empty: a grain in the
    far corner is (surface - its top) deep, exactly; a grain next to the empty cell is judged
    by the floor (depth = -its top)."""
    c = ContainerGeometry(kind="box", size=(0.08, 0.08, 0.1), wall_thickness=0.01, friction=0.5)
    cell = 0.02
    centres = (np.arange(4) + 0.5) * cell - 0.04
    xy = np.array([(x, y) for x in centres for y in centres][1:])  # no grain in cell (0, 0)
    pos = np.column_stack([xy, np.full(len(xy), 0.045)])
    probe = np.array([[centres[3], centres[3], 0.01], [centres[1], centres[0], 0.01]])
    allpos = np.vstack([pos, probe])
    radius = np.full(len(allpos), 0.005)
    resting = np.ones(len(allpos), bool)
    depth = local_depth(c, allpos, radius, resting, cell)
    np.testing.assert_allclose(depth[-2], 0.05 - 0.015, atol=1e-12)
    np.testing.assert_allclose(depth[-1], 0.0 - 0.015, atol=1e-12)
    # grains that are not at rest do not make the surface
    moving = resting.copy()
    moving[:len(pos)] = False
    np.testing.assert_allclose(local_depth(c, allpos, radius, moving, cell)[-2], -0.015, atol=1e-12)


def test_local_depth_ignores_cells_outside_a_cylinder():
    """In a cylinder, the corner cells of the grid lie outside the wall and hold no grain:
    they must not lower the surface of a grain near the wall."""
    c = ContainerGeometry(kind="cylinder", size=(0.1, 0.1, 0.1), wall_thickness=0.01, friction=0.5)
    cell = 0.02
    centres = (np.arange(5) + 0.5) * cell - 0.05
    xy = np.array([(x, y) for x in centres for y in centres if np.hypot(x, y) < 0.05])
    pos = np.column_stack([xy, np.full(len(xy), 0.045)])
    probe = np.array([[centres[1], centres[0], 0.01]])  # its neighbour (0, 0) is outside the wall
    allpos = np.vstack([pos, probe])
    depth = local_depth(c, allpos, np.full(len(allpos), 0.005), np.ones(len(allpos), bool), cell)
    np.testing.assert_allclose(depth[-1], 0.05 - 0.015, atol=1e-12)


@pytest.fixture(scope="module")
def frozen_run(monkeypatch_module):
    """A 240-sphere pour in a narrow box, freezing grains 1.5 diameters deep, with the poses
    of every grain at the moment it froze recorded."""
    recorded = {}
    freeze = cpu.Simulation.freeze

    def spy(self, indices):
        recorded.update({int(i): q.copy() for i, q in zip(indices, self.qpos(indices))})
        freeze(self, indices)

    monkeypatch_module.setattr(cpu.Simulation, "freeze", spy)
    spec = S.PackSpec(grain_count=240, seed=1, container=S.Container(size=(0.06, 0.06, 0.1)),
                      solver=S.SolverSettings(freeze_depth=1.5, freeze_interval=0.05))
    return build_pack(spec), recorded


@pytest.fixture(scope="module")
def monkeypatch_module():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


def test_frozen_grains_keep_their_poses_and_contacts(frozen_run):
    pack, recorded = frozen_run
    diag = pack.provenance["layers"][0]
    assert diag["frozen"] == len(recorded) > 50 and diag["freeze_events"] >= 1
    ids = np.array(sorted(recorded))
    poses = np.array([recorded[i] for i in ids])
    # a frozen grain never moves again: its pose in the output is the one it froze with
    np.testing.assert_array_equal(pack.position[ids], poses[:, :3])
    np.testing.assert_array_equal(pack.quaternion[ids], poses[:, 3:])
    # frozen grains are ordinary grains of the output: live again, not cemented
    assert pack.active.all() and not pack.cemented.any()
    # their contacts are there, among themselves too, and every grain is supported
    pairs = pack.contacts.pairs
    is_frozen = np.zeros(pack.n + 1, bool)
    is_frozen[ids] = True
    both = is_frozen[pairs[:, 0]] & (pairs[:, 1] >= 0) & is_frozen[np.maximum(pairs[:, 1], 0)]
    assert both.sum() >= len(ids)  # at least as many frozen-frozen contacts as frozen grains
    touched = np.zeros(pack.n, bool)
    touched[pairs[pairs >= 0]] = True
    assert touched[ids].all()
    assert pack.provenance["unsupported_grains"] == 0
    # the stored scene is the final one, every grain on a free joint (no frozen geometry left)
    import mujoco
    model = mujoco.MjModel.from_xml_string(pack.model_xml)
    assert model.njnt == pack.n


def test_thread_count_defaults_to_the_cores_and_is_recorded():
    opts = resolve_solver(S.SolverSettings(), 0.01)
    assert opts.threads == available_cores() >= 1
    assert resolve_solver(S.SolverSettings(threads=3), 0.01).threads == 3
