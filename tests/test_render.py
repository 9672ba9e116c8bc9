"""Pictures of packs: software rasterizer, MuJoCo's renderer where OpenGL exists, PNG, CLI."""

from dataclasses import replace

import numpy as np
import pytest

from particula_mj.analysis import random_sphere_pack
from particula_mj.cli import main
from particula_mj.render import (PALETTE, View, grain_colors, opengl_platform, render_mesh, render_pack,
                                 write_png)

W, H = 200, 150


@pytest.fixture(scope="module")
def pack():
    return random_sphere_pack(80, 0.01, solid_fraction=0.45, polydispersity=0.2, seed=3)


@pytest.fixture(scope="module")
def two_layers(pack):
    """The same spheres split at mid height into layer 0 (bottom) and layer 1 (top)."""
    z = pack.position[:, 2]
    return replace(pack, layer=(z > np.median(z)).astype(int))


def _grain_fraction(img):
    """Share of pixels that are neither the white background nor the grey floor."""
    f = img.astype(float) / 255
    grey = (f.max(axis=2) - f.min(axis=2)) < 0.04
    return float((~grey).mean())


def test_software_image_shape_and_content(pack):
    img = render_pack(pack, width=W, height=H, backend="software")
    assert img.shape == (H, W, 3) and img.dtype == np.uint8
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 50          # shaded, several colours
    assert 0.15 < _grain_fraction(img) < 0.9                         # grains cover a fair part
    assert (img == 255).all(axis=2).mean() > 0.05                    # and the background shows


def test_size_colours_span_the_colour_map(pack):
    colors, legend = grain_colors(pack, "size")
    assert colors.shape == (pack.n, 3) and legend["kind"] == "continuous"
    assert legend["vmin"] < legend["vmax"]
    small, large = colors[np.argmin(pack.equivalent_diameter)], colors[np.argmax(pack.equivalent_diameter)]
    assert np.abs(small - large).sum() > 0.5


def test_colour_by_values_or_rgb(pack):
    colors, legend = grain_colors(pack, np.arange(pack.n, dtype=float))
    assert legend == {"kind": "continuous", "label": "value", "vmin": 0.0, "vmax": pack.n - 1.0}
    assert not np.allclose(colors[0], colors[-1])
    rgb = np.tile([1.0, 0.0, 0.0], (pack.n, 1))
    assert np.array_equal(grain_colors(pack, rgb)[0], rgb)
    img = render_pack(pack, color_by=rgb, width=W, height=H, backend="software", floor=False)
    f = img.astype(float)
    assert ((f[..., 0] > f[..., 1] + 40) & (f[..., 0] > f[..., 2] + 40)).mean() > 0.15
    with pytest.raises(ValueError, match="shape"):
        grain_colors(pack, np.zeros(3))


def test_subset_of_grains(pack):
    low = pack.position[:, 2] < np.median(pack.position[:, 2])
    full = render_pack(pack, width=W, height=H, backend="software", view=View(azimuth=45, elevation=-25,
                       distance=0.12, lookat=(0, 0, 0.02)))
    half = render_pack(pack, width=W, height=H, backend="software", grains=low, view=View(
                       azimuth=45, elevation=-25, distance=0.12, lookat=(0, 0, 0.02)))
    assert _grain_fraction(half) < _grain_fraction(full)
    same = render_pack(pack, width=W, height=H, backend="software", grains=np.flatnonzero(low), view=View(
                       azimuth=45, elevation=-25, distance=0.12, lookat=(0, 0, 0.02)))
    assert np.array_equal(half, same)
    with pytest.raises(ValueError, match="grains"):
        render_pack(pack, grains=[pack.n], backend="software")
    with pytest.raises(ValueError, match="no grains"):
        render_pack(pack, grains=np.zeros(pack.n, bool), backend="software")


def _hue_masks(img):
    f = img.astype(float) / 255
    blue = (f[..., 2] > f[..., 0] + 0.2) & (f[..., 2] > f[..., 1])      # PALETTE[0]
    orange = (f[..., 0] > f[..., 2] + 0.3) & (f[..., 0] > f[..., 1])    # PALETTE[1]
    return blue, orange


def test_colour_by_layer_gives_each_layer_its_colour(two_layers):
    colors, legend = grain_colors(two_layers, "layer")
    assert legend["kind"] == "categorical" and len(legend["labels"]) == 2
    assert np.allclose(colors[two_layers.layer == 0], PALETTE[0])
    assert np.allclose(colors[two_layers.layer == 1], PALETTE[1])
    img = render_pack(two_layers, color_by="layer", width=W, height=H, view="front", backend="software")
    blue, orange = _hue_masks(img)
    assert blue.mean() > 0.05 and orange.mean() > 0.05
    rows = np.arange(H)[:, None]
    assert (rows * orange).sum() / orange.sum() < (rows * blue).sum() / blue.sum()   # top layer above

    single = render_pack(two_layers, color_by="group", width=W, height=H, view="front", backend="software")
    blue, orange = _hue_masks(single)
    assert blue.mean() > 0.1 and orange.mean() < 0.005               # one group: one colour


def test_view_changes_the_picture_and_is_validated(pack):
    a = render_pack(pack, width=W, height=H, view="iso", backend="software", supersample=1)
    b = render_pack(pack, width=W, height=H, view=View(azimuth=0, elevation=-60), backend="software",
                    supersample=1)
    assert np.abs(a.astype(int) - b).mean() > 5
    with pytest.raises(ValueError, match="view"):
        render_pack(pack, view="diagonal", backend="software")
    empty = render_pack(pack, width=W, height=H, backend="software", floor=False,
                        view=View(distance=1e-4, lookat=(1.0, 1.0, 1.0)))      # looking away from the pack
    assert (empty == 255).all()
    with pytest.raises(ValueError, match="elevation"):
        View(elevation=95)
    with pytest.raises(ValueError, match="color_by"):
        render_pack(pack, color_by="colour", backend="software")
    with pytest.raises(ValueError, match="width"):
        render_pack(pack, width=0, backend="software")
    with pytest.raises(ValueError, match="backend"):
        render_pack(pack, backend="povray")


@pytest.mark.skipif(opengl_platform() is None, reason="no OpenGL context (EGL/OSMesa/GLFW) on this machine")
def test_mujoco_renderer_draws_the_same_scene(pack):
    gl = render_pack(pack, width=W, height=H, backend="mujoco")
    sw = render_pack(pack, width=W, height=H, backend="software")
    assert gl.shape == (H, W, 3) and gl.dtype == np.uint8
    assert len(np.unique(gl.reshape(-1, 3), axis=0)) > 50
    assert 0.15 < _grain_fraction(gl) < 0.9
    # same camera: the grains cover nearly the same pixels
    assert abs(_grain_fraction(gl) - _grain_fraction(sw)) < 0.1


def test_png_round_trip(tmp_path):
    mpimg = pytest.importorskip("matplotlib.image")
    rng = np.random.default_rng(0)
    img = rng.integers(0, 256, (23, 37, 3), dtype=np.uint8)
    img[:10] = 200                                                    # rows that compress
    path = write_png(tmp_path / "x.png", img)
    back = mpimg.imread(path)
    assert back.shape == img.shape
    assert np.array_equal(np.round(back * 255).astype(np.uint8), img)


def test_render_mesh_vertex_colours(tmp_path):
    from particula_mj.grains import grain_metrics, perlin_grain
    from particula_mj.render import colormap

    g = perlin_grain(amplitude=0.5, frequency=3, seed=2)
    h = grain_metrics(g).vertex_curvature
    img = render_mesh(g.vertices, g.faces, vertex_colors=colormap(h), width=120, height=120,
                      path=tmp_path / "grain.png")
    assert img.shape == (120, 120, 3)
    assert (tmp_path / "grain.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert 0.2 < _grain_fraction(img) < 0.9
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 100


def test_cli_render(pack, tmp_path, capsys):
    h5 = pack.save(tmp_path / "pack.h5")
    out = tmp_path / "pack.png"
    rc = main(["render", str(h5), "--out", str(out), "--color-by", "layer", "--width", str(W), "--height", str(H),
               "--backend", "software"])
    assert rc == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "wrote" in capsys.readouterr().out


@pytest.mark.parametrize("args, message", [
    (["--color-by", "colour"], "--color-by"),
    (["--out", "pack.jpg"], ".png"),
    (["--width", "3"], "width"),
])
def test_cli_render_bad_input_is_one_line(pack, tmp_path, capsys, args, message):
    h5 = pack.save(tmp_path / "pack.h5")
    argv = ["render", str(h5), "--out", str(tmp_path / "p.png"), "--backend", "software"] + args
    if args[0] == "--out":
        argv = ["render", str(h5), "--out", str(tmp_path / args[1]), "--backend", "software"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("particula-mj: error:") and message in err


def test_cli_render_missing_file(tmp_path, capsys):
    assert main(["render", str(tmp_path / "nope.h5"), "--out", str(tmp_path / "p.png")]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
