"""The ``particula-mj render`` subcommand."""

from __future__ import annotations

from dataclasses import replace

from .. import argtypes
from ..io.paths import check_output_file
from .draw import choose_backend, render_pack
from .scene import BACKENDS, COLOR_BY, VIEWS, as_view


def add_render_parser(sub) -> None:
    """The ``particula-mj render`` subcommand."""
    p = sub.add_parser("render", help="draw a pack to a PNG image",
                       description="Draw a pack file's grains on the container floor (MuJoCo's OpenGL renderer "
                                   "where available, else a software rasterizer) and write a PNG.")
    p.add_argument("pack", help="pack file (.h5) written by 'particula-mj run'")
    p.add_argument("--out", default="pack.png", help="PNG file to write, its folder must exist (default pack.png)")
    p.add_argument("--color-by", dest="color_by", choices=COLOR_BY, default="size",
                   help="colour grains by size (equivalent diameter), group or layer (default size)")
    p.add_argument("--width", type=argtypes.positive_int, default=800, help="image width in pixels, >= 1 (default 800)")
    p.add_argument("--height", type=argtypes.positive_int, default=600,
                   help="image height in pixels, >= 1 (default 600)")
    p.add_argument("--view", choices=tuple(VIEWS), default="iso", help="camera direction (default iso)")
    p.add_argument("--azimuth", type=float, help="camera azimuth, degrees about z (default: the view's)")
    p.add_argument("--elevation", type=float, help="camera elevation, degrees, negative looks down "
                   "(default: the view's)")
    p.add_argument("--backend", choices=BACKENDS, default="auto", help="renderer: auto picks MuJoCo's OpenGL "
                   "renderer where a context exists, else the software rasterizer (default auto)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(handler=cmd_render)


def cmd_render(args) -> int:
    """Handler of ``particula-mj render``."""
    from ..pack import Pack

    out = check_output_file("--out", args.out, (".png",))
    view = as_view(args.view)
    if args.azimuth is not None:
        view = replace(view, azimuth=args.azimuth)
    if args.elevation is not None:
        view = replace(view, elevation=args.elevation)
    pack = Pack.load(args.pack)
    backend = choose_backend(args.backend)
    render_pack(pack, out, color_by=args.color_by, width=args.width, height=args.height, view=view,
                backend=backend)
    if not args.quiet:
        print(f"wrote {out} ({args.width} x {args.height}, {pack.n} grains, {backend} renderer)")
    return 0
