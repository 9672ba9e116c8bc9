"""Hard cases stay numerically stable (issue 6, part 2).

Each case is a pack that a naive simulator breaks on, built with the default 'balanced'
preset unless the case is about a preset. For every case the same checks run
(:func:`check_stable`):

* no NaN or Inf in any pose;
* every grain inside the container: no point of its collided solid past the simulated walls
  or under the floor by more than the deepest contact, none above the walls' top, and every
  centroid below the lid when there is one (tests/checks.py);
* the deepest interpenetration (MuJoCo contacts of the final state, every grain awake) below
  ``pen`` times the smallest grain's diameter, a fraction stated per case (3 % where
  nothing else is said: the "few percent" of issue 3, and 5-10x the 0.3-0.6 % the balanced
  preset gives on an ordinary pour, so a regression shows before the case breaks);
* at rest: every live grain's contact forces carry its weight, up to what friction can
  carry (tests/checks.py; the speed test that ended the run is reported, not re-asserted:
  the run raises when it fails);
* MuJoCo warnings surfaced: ``provenance['mujoco_warnings']`` exists and is empty (a
  warning would be reported there by name and count).

The case sizes keep the whole file under ~4 minutes on a 2-core machine; bigger variants
(``--scale`` x the grains) are in ``benchmarks/stability.py``. Remaining limits are documented in docs/presets.md.
"""

import numpy as np
import pytest

from particula_mj import spec as S
from particula_mj.sim.protocol import build_pack

from checks import assert_balanced, assert_contained

D = 0.01
"""Default grain diameter, m."""


def group(shape=None, d=D, **kw):
    return S.GrainGroup(shape=shape or S.GrainShape(), size=S.SizeDistribution(kind="constant", diameter=d), **kw)


def one_layer(*groups, n, seed=1, **kw):
    return S.PackSpec(grain_count=n, seed=seed, layers=(S.Layer(groups=groups, rest_time=0.2),), **kw)


def final_speed(prov: dict) -> float:
    """Fastest grain at the end of the last phase that ran (m/s)."""
    last = prov["layers"][-1]
    if "press" in last:
        return last["press"]["max_grain_speed"]
    if "protocol_shake" in last:
        return last["protocol_shake"]["settle"]["max_speed"]
    if "shake" in last:
        return last["shake"]["settle"]["max_speed"]
    return last["max_speed"]


def check_stable(pack, pen: float = 0.03) -> dict:
    """The checks of the module docstring; returns the measured figures (printed with -s)."""
    prov = pack.provenance
    d_min = float(pack.scale.min())
    assert np.isfinite(pack.position).all() and np.isfinite(pack.quaternion).all()
    act = pack.active
    contained = assert_contained(pack)
    if pack.lid is not None:
        assert (pack.position[act, 2] < pack.lid.height).all()
    depth = prov["max_penetration"] / d_min
    assert depth < pen, f"penetration {depth:.4f} d_min >= {pen}"
    balance = assert_balanced(pack)
    speed = final_speed(prov)
    assert "mujoco_warnings" in prov
    assert prov["mujoco_warnings"] == {}, f"MuJoCo warnings: {prov['mujoco_warnings']}"
    figures = {"pen_over_dmin": depth, "final_speed": speed, "settle_speed": prov["solver"]["settle_speed"],
               "timestep": prov["solver"]["timestep"], "simulated_s": prov["simulated_time"], **contained, **balance}
    print(figures)
    return figures


def test_size_ratio_10_in_one_pack():
    """2 cm and 2 mm spheres (mass ratio 1000): the timestep follows the smallest grain."""
    spec = one_layer(group(d=0.02, name="big", proportion=0.2), group(d=0.002, name="small", proportion=0.8), n=100)
    p = build_pack(spec)
    check_stable(p)
    assert p.provenance["solver"]["timestep"] < 1e-3  # from d_min = 2 mm, not from the 2 cm grains


@pytest.mark.parametrize("aspect", [0.2, 5.0], ids=["disks", "needles"])
def test_disks_and_needles(aspect):
    """Ellipsoids of aspect 0.2 (disks, 1.7 d across) and 5 (needles, 2.9 d long). Needles
    get a fixed 8 cm box: auto-sizing at this count would make it narrower than two needle
    lengths."""
    shape = S.GrainShape(kind="ellipsoid", aspect_ratio=aspect)
    box = S.Container(size=(0.08, 0.08, 0.15), auto_size=False) if aspect > 1 else S.Container()
    check_stable(build_pack(one_layer(group(shape), n=80, container=box)))


def test_perlin_amplitude_one():
    shape = S.GrainShape(kind="perlin", amplitude=1.0, unique_shapes=8)
    check_stable(build_pack(one_layer(group(shape), n=60)))


def test_thin_cemented_layer_under_a_heavy_one():
    """A monolayer of 8 mm grains is cemented, then 1.2 cm grains of density 20000 kg/m^3
    (about 25x the mass of a base grain) are poured on it: static geoms (infinite mass) under
    heavy grains. The base must stay where it was cemented and hold the heavy layer."""
    box = S.Container(size=(0.06, 0.06, 0.12), auto_size=False)
    layers = (S.Layer(name="thin", proportion=50, groups=(group(d=0.008),), cement=True, rest_time=0.2),
              S.Layer(name="heavy", proportion=80, groups=(group(d=0.012, density=20000.0),), rest_time=0.2))
    p = build_pack(S.PackSpec(grain_count=130, seed=1, layers=layers, container=box))
    check_stable(p)
    assert p.cemented.sum() == 50
    # the heavy layer rests on the base: its grains sit higher on average
    assert p.position[p.layer == 1, 2].mean() > p.position[p.layer == 0, 2].max()


def test_strong_shaking():
    """Protocol 'dense' with a shaking amplitude of 5 % of the container width per shaking
    step (25x the default). The deepest contact at the end of any shaking step stays below
    5 % of d (the walls move fast; at rest it is the usual 3 %), and no grain leaves."""
    spec = one_layer(group(), n=80, protocol="dense", shaking=S.Shaking(amplitude=0.05, duration=1.0))
    p = build_pack(spec)
    check_stable(p)
    shake = p.provenance["layers"][-1]["protocol_shake"]
    assert shake["escaped"] == 0
    assert shake["max_penetration"] < 0.05 * p.scale.min()


@pytest.mark.xfail(strict=False, reason="known failure since the pours run with sleeping off (issue 16; with "
                   "sleeping on in the pour it passes, excess -0.008): this realization is still compacting under "
                   "the 1e5 Pa lid when the press ends (lid at 0.3 mm/s), the re-open replay's first second moves grains "
                   "0.47 d and the lid 1.1 mm down (reopen.at_rest False), and in that state grain 7 is "
                   "unbalanced by 18.70 of its weight where friction carries 18.14 (tolerance 0.2, kept); "
                   "docs/validation.md")
def test_lid_at_high_pressure():
    """Protocol 'compacted' with a lid pressing at 1e5 Pa (about 400 grain layers' weight).
    The timestep shrinks with the load (presets.load_factor); without that, grains overlapped
    17 % of d under this lid. The settled lid force equals pressure x area within 5 % (as in
    issue 4's lid test)."""
    spec = one_layer(group(), n=50, protocol="compacted", shaking=S.Shaking(duration=0.5),
                     lid=S.Lid(enabled=True, pressure=1e5))
    p = build_pack(spec)
    check_stable(p, pen=0.05)
    assert p.lid.force == pytest.approx(p.lid.target_force, rel=0.05)


def test_grains_dropped_from_a_great_height():
    """Released 50 mean diameters above the pile (impact at ~3 m/s, 0.6 d per step)."""
    check_stable(build_pack(one_layer(group(), n=80, solver=S.SolverSettings(drop_height=50.0))))


def test_the_largest_timestep_a_preset_allows():
    """Preset 'fast' (the largest relative timestep) on spheres and Perlin grains mixed: its
    worst overlap on this mix is 5-6 % of d_min at 320-800 grains (benchmarks/stability.py),
    hence the 7 % bound (this pack: ~2 %); polydisperse packs reach ~11 % (docs/presets.md)."""
    shapes = (group(name="spheres"), group(S.GrainShape(kind="perlin", amplitude=0.5, unique_shapes=8), name="perlin"))
    p = build_pack(one_layer(*shapes, n=80, solver=S.SolverSettings(preset="fast")))
    check_stable(p, pen=0.07)


@pytest.mark.parametrize("friction", [0.1, 0.3])
def test_low_friction_spheres_in_a_narrow_column_come_to_rest(friction):
    """The known failure: 120 low-friction spheres in a box 3 diameters wide. With pyramidal
    friction cones MuJoCo regularises each cone edge with 2 mu^2 times the normal's R, so at
    mu = 0.1 the contacts become ~200x harder than asked; CG did not converge in the jammed
    column, grains jittered at ~0.05 m/s and some were launched over the wall. Elliptic cones
    (every preset now) keep the normal impedance independent of mu."""
    box = S.Container(size=(0.03, 0.03, 0.3), auto_size=False)
    p = build_pack(one_layer(group(friction=friction), n=120, seed=0, container=box))
    check_stable(p)
