"""One entry point for every picture format: Graphviz when installed (and
wanted), the built-in layout otherwise."""

from __future__ import annotations

from catkinpy.graphview.dot import dot_program, run_dot, to_dot
from catkinpy.graphview.layout import layout
from catkinpy.graphview.model import GraphModel
from catkinpy.graphview.png import render_png
from catkinpy.graphview.svg import render_html, render_svg

TITLE = "ROS graph"


def render_file(model: GraphModel, suffix: str, *, use_dot: bool = True) -> tuple[bytes, str]:
    """(file content, how it was laid out) for `suffix` (.dot .gv .svg .png .html .htm)."""
    source = to_dot(model, TITLE)
    if suffix in (".dot", ".gv"):
        return source.encode(), "Graphviz source"
    program = dot_program() if use_dot else None
    if program is not None:
        how = f"laid out by {program}"
        if suffix == ".png":
            return run_dot(source, "png", program), how
        svg = run_dot(source, "svg", program).decode()
    else:
        how = "built-in layout"
        drawing = layout(model)
        if suffix == ".png":
            return render_png(drawing), how
        svg = render_svg(drawing, TITLE)
    if suffix in (".html", ".htm"):
        return render_html(svg, TITLE).encode(), how
    return svg.encode(), how
