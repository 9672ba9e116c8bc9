"""benchmarks/reopen_rounds.py measures the package's re-open replay: with its last round
stopped as the package stops it, it reaches the package's verdict and leaves the package's
state, bit for bit, so its per-round figures describe the replay the package runs."""

import sys
from pathlib import Path

import numpy as np
import pytest

from particula_mj.sim import protocol

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import reopen_rounds  # noqa: E402


@pytest.mark.parametrize("scene, n, seed", [("pour-sphere", 60, 3), ("pour-perlin", 40, 1)])
def test_the_instrumented_replay_is_the_package_replay(scene, n, seed, monkeypatch):
    spec = reopen_rounds.scene_spec(scene, n, seed, 0.3, "monodisperse")
    reference = protocol.build_pack(spec)
    log: list = []
    monkeypatch.setattr(protocol, "settle_for_reopening", reopen_rounds.instrumented_replay(2, log, stop_last=True))
    pack = protocol.build_pack(spec)
    ours, theirs = pack.provenance["reopen"], reference.provenance["reopen"]
    assert (ours["rounds"], ours["at_rest"]) == (theirs["rounds"], theirs["at_rest"])
    assert len(log) == 2 and all(r["ticks"] for r in log)
    assert log[0]["passes"] == (theirs["rounds"] == 1 and theirs["at_rest"])
    np.testing.assert_array_equal(pack.position, reference.position)
    np.testing.assert_array_equal(pack.quaternion, reference.quaternion)
