"""All six Particula example files run end to end (reduced grain count for CI)."""

from pathlib import Path

import numpy as np
import pytest

from particula_mj.grains.distributions import split_counts
from particula_mj.io.particula import read_parameters
from particula_mj.container import inside_container
from particula_mj.sim.protocol import build_pack
from particula_mj.examples import examples_dir

EXAMPLES = examples_dir()  # Particula's example files, shipped in particula_mj/assets/particula
FILES = sorted(EXAMPLES.glob("Parameters_*.txt"))
CI_GRAINS = 40


def test_all_six_examples_are_there():
    assert len(FILES) == 6


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_example_runs(path):
    spec = read_parameters(path).with_value("grain_count", CI_GRAINS)
    pack = build_pack(spec)
    assert pack.n == CI_GRAINS
    assert np.isfinite(pack.position).all()
    active = pack.active
    assert inside_container(pack.container, pack.position[active], pack.bounding_radius()[active]).all()
    assert pack.provenance["max_penetration"] < 0.05 * pack.scale.min()
    # grains per bed follow the bed proportions (largest remainder; a 1 % bed may get none)
    expected = split_counts(CI_GRAINS, [layer.proportion for layer in spec.layers])
    assert np.bincount(pack.layer, minlength=len(spec.layers)).tolist() == list(expected)
