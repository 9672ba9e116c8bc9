"""The ``particula-mj render`` subcommand."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from .draw import choose_backend, render_pack
from .scene import BACKENDS, COLOR_BY, VIEWS, as_view

def add_render_parser(sub) -> None:
    """The ``particula-mj render`` subcommand."""
    p = sub.add_parser("render", help="draw a pack to a PNG image",
                       description="Draw a pack file's grains on the container floor (MuJoCo's OpenGL renderer "
                                   "where available, else a software rasterizer) and write a PNG.")
    p.add_argument("pack", help="pack file (.h5) written by 'particula-mj run'")
    p.add_argument("--out", default="pack.png", help="PNG output (default pack.png)")
    p.add_argument("--color-by", dest="color_by", choices=COLOR_BY, default="size",
                   help="colour grains by size (equivalent diameter), group or layer (default size)")
    p.add_argument("--width", type=int, default=800, help="pixels (default 800)")
    p.add_argument("--height", type=int, default=600, help="pixels (default 600)")
    p.add_argument("--view", choices=tuple(VIEWS), default="iso", help="camera direction (default iso)")
    p.add_argument("--azimuth", type=float, help="degrees about z (overrides the view's)")
    p.add_argument("--elevation", type=float, help="degrees, negative looks down (overrides the view's)")
    p.add_argument("--backend", choices=BACKENDS, default="auto", help="renderer (default auto)")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(handler=cmd_render)


def cmd_render(args) -> int:
    """Handler of ``particula-mj render``."""
    from ..pack import Pack

    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise ValueError(f"--out = '{args.out}': must end in .png")
    if not out.parent.exists():
        raise ValueError(f"--out = '{args.out}': folder {str(out.parent)!r} does not exist")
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
