"""Progress bars on stderr: the pour shows its settling, a sweep its finished realizations."""

from particula_mj import spec as S
from particula_mj.sim import batch
from particula_mj.sim.protocol import build_pack
from particula_mj.sim.settle import Progress, show_progress


def _frames(text: str) -> list[str]:
    return [f.strip() for f in text.replace("\r", "\n").splitlines() if f.strip()]


def test_pour_bar_shows_the_settling_phase(capsys):
    spec = S.PackSpec(grain_count=20, layers=(S.Layer(name="bed", rest_time=0.1),))
    pack = build_pack(spec, progress="always")
    frames = _frames(capsys.readouterr().err)
    poured = [f for f in frames if f.startswith("bed:") and "/20" in f]
    settling = [f for f in frames if f.startswith("layer 'bed': settling:")]
    assert poured and settling
    assert "fastest" in settling[0] and f"settle {pack.provenance['solver']['settle_speed']:.3g} m/s" in settling[0]
    assert settling[-1].split(": settling: ")[1].startswith("100%")  # at rest: the fastest grain is below


def test_settling_fraction_is_logarithmic_in_the_speed(capsys):
    bar = Progress(10, "always")
    bar.settling("rest", 1.0, 0.01, 0.0)       # the phase starts at 1 m/s: 0 %
    assert bar.bar.n == 0
    bar.settling("rest", 0.1, 0.01, 0.1)       # half way on a log scale from 1 to 0.01 m/s
    assert bar.bar.n == 50
    bar.settling("rest", 0.005, 0.01, 0.2)
    assert bar.bar.n == 100
    bar.close()
    assert not show_progress(False) and show_progress("always")


def test_realization_bar_counts_finished_packs(monkeypatch, capsys):
    def fake_build_one(spec, out_dir=None, wall_band=4.0):
        return batch.Summary(spec.seed, spec.grain_count, 0.4, 0.35, 5.0, 0.001, 1.0)

    monkeypatch.setattr(batch, "build_one", fake_build_one)
    out = batch.realizations(S.PackSpec(), 3, backend="cpu", workers=1, progress="always")
    assert len(out) == 3
    frames = _frames(capsys.readouterr().err)
    assert any(f.startswith("realizations (cpu): 100%") and "3/3" in f for f in frames)
    batch.realizations(S.PackSpec(), 2, backend="cpu", workers=1)  # default: no bar
    assert capsys.readouterr().err == ""
