"""Writing drawn states to a file: SVG, PNG or PDF through Graphviz's `dot`, DOT text, or JSON.

The file's suffix picks the format.  Every file is written whole or not at all
(`replace_file`), and without `dot` the DOT text is written instead, with how to install it.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path

import graphviz

from tomcli.errors import TomError
from tomcli.interfaces.draw.graphs import Snapshot, evolution_graph, state_graph
from tomcli.interfaces.draw.models_json import models_json
from tomcli.interfaces.replace_file import replace_file
from tomcli.json_lines import json_text

FORMATS = {".svg": "svg", ".png": "png", ".pdf": "pdf", ".dot": "dot", ".gv": "dot", ".json": "json"}
SUFFIXES = ".svg, .png, .pdf, .dot or .json"
INSTALL_DOT = (
    "Graphviz's 'dot' program is needed for SVG, PNG and PDF: install it with "
    "'sudo apt-get install graphviz' (Debian/Ubuntu), 'brew install graphviz' (macOS) "
    "or from https://graphviz.org/download/"
)


class DotMissing(Exception):
    """`dot` is not installed; the DOT text was written to `written` instead."""

    def __init__(self, written: Path) -> None:
        super().__init__(INSTALL_DOT)
        self.written = written


def output_format(path: Path) -> str:
    """The format a file name asks for, or a `TomError` naming the ones there are."""
    try:
        return FORMATS[path.suffix.lower()]
    except KeyError:
        raise TomError(
            f"cannot draw to '{path}': unknown picture format '{path.suffix or '(none)'}'",
            expected=", ".join(sorted(FORMATS)),
            hint=f"name the output file out.svg; the formats are {SUFFIXES}",
        ) from None


TEXT_FORMATS = ("dot", "json", "svg")  # what standard output (`-o -`) can take; PNG and PDF need a file


def drawing_data(
    snapshots: list[Snapshot],
    kind: str,
    *,
    steps: bool = False,
    hide_observability: bool = False,
    dpi: float | None = None,
) -> bytes:
    """The last state (or with `steps` the whole evolution) in the format `kind`; SVG, PNG and PDF
    raise `graphviz.ExecutableNotFound` without `dot`."""
    if kind == "json":
        chosen = snapshots if steps else snapshots[-1:]
        return (json_text(models_json(chosen)) + "\n").encode()
    if steps:
        graph = evolution_graph(snapshots, hide_observability)
    else:
        graph = state_graph(snapshots[-1], hide_observability)
    return picture_data(graph, kind, dpi)


def write_drawing(
    snapshots: list[Snapshot],
    path: Path,
    *,
    steps: bool = False,
    hide_observability: bool = False,
    dpi: float | None = None,
    fallback: Path | None = None,
) -> Path:
    """The last state (or with `steps` the whole evolution) in the format `path` names (without
    `dot`, the DOT text goes to `fallback`, by default `path` as .dot)."""
    drawn = partial(drawing_data, snapshots, steps=steps, hide_observability=hide_observability, dpi=dpi)
    try:
        return _write(path, drawn(output_format(path)))
    except graphviz.ExecutableNotFound:
        raise DotMissing(_write(fallback or path.with_suffix(".dot"), drawn("dot"))) from None


def write_picture(
    graph: graphviz.Digraph, path: Path, dpi: float | None = None, fallback: Path | None = None
) -> Path:
    """Write SVG/PNG/PDF with `dot`, or the DOT text; without `dot`, write DOT and raise `DotMissing`."""
    try:
        return _write(path, picture_data(graph, output_format(path), dpi))
    except graphviz.ExecutableNotFound:
        dot_text = picture_data(graph, "dot", dpi)
        raise DotMissing(_write(fallback or path.with_suffix(".dot"), dot_text)) from None


def picture_data(graph: graphviz.Digraph, kind: str, dpi: float | None = None) -> bytes:
    """A graph as DOT text, or drawn by `dot` (`graphviz.ExecutableNotFound` without it)."""
    if dpi is not None:
        graph = graph.copy()
        graph.attr(dpi=f"{dpi:g}")
    if kind == "dot":
        return graph.source.encode("utf-8")
    return graph.pipe(format=kind)


def _write(path: Path, data: bytes) -> Path:
    try:
        replace_file(path, data)
    except OSError as error:
        raise TomError(
            f"cannot write '{path}': {error.strerror}",
            source=str(path),
            hint="check that the folder exists and is writable",
        ) from None
    return path
