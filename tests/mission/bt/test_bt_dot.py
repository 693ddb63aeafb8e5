"""bt_check --dot rendered by Graphviz (the independent peer): the SVG must
show every node with its label and its kind's shape, edges without labels,
children left to right in tick order, and dot must not warn."""

import os
import shutil
import subprocess
import xml.etree.ElementTree as ET

import pytest

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
SVG = "{http://www.w3.org/2000/svg}"


@pytest.fixture
def bt_check(request):
    return request.config.getoption("--bt-check")


def shape_of(group):
    """The Graphviz shape drawn for one node <g>, from its outline element."""
    if group.find(SVG + "ellipse") is not None:
        return "ellipse"
    if group.find(SVG + "path") is not None:
        return "rounded box"  # style=rounded boxes are drawn as a path
    points = group.find(SVG + "polygon").get("points").split()
    # Graphviz closes polygons by repeating the first point.
    return {5: "box", 7: "hexagon", 8: "folder"}.get(len(points), f"{len(points)}-point polygon")


@pytest.fixture
def svg(bt_check, tmp_path):
    assert shutil.which("dot"), "Graphviz missing: tools/setup.sh deps installs it"
    dot = tmp_path / "trees.dot"
    result = subprocess.run([bt_check, os.path.join(DATA, "demo.yaml"),
                             os.path.join(DATA, "include_main.yaml"), "--dot", str(dot)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stdout
    rendered = subprocess.run(["dot", "-Tsvg", str(dot)], capture_output=True, text=True,
                              timeout=60)
    assert rendered.returncode == 0, rendered.stderr
    assert rendered.stderr == ""  # no "Warning: ..." (e.g. a node style on an edge)
    return ET.fromstring(rendered.stdout)


def groups(svg, kind):
    return [g for g in svg.iter(SVG + "g") if g.get("class") == kind]


def nodes_by_label(svg):
    """'name/type' (or type) -> (shape, label lines, centre x)."""
    out = {}
    for g in groups(svg, "node"):
        lines = [t.text for t in g.findall(SVG + "text")]
        x = float(g.find(SVG + "text").get("x"))
        out[lines[0] if len(lines) == 1 else "/".join(lines[:2])] = (shape_of(g), lines, x)
    return out


def test_every_node_has_its_label_and_shape(svg):
    nodes = nodes_by_label(svg)
    expected = {
        "mission/Fallback": ("rounded box", ["mission", "Fallback"]),
        "guarded/ReactiveSequence": ("rounded box", ["guarded", "ReactiveSequence"]),
        "battery_ok/ScriptedCondition": (
            "ellipse", ["battery_ok", "ScriptedCondition", "statuses: SUCCESS,SUCCESS,FAILURE"]),
        "Timeout/seconds: 1.0": ("hexagon", ["Timeout", "seconds: 1.0"]),
        "approach/ScriptedAction": ("box", ["approach", "ScriptedAction", "statuses: RUNNING"]),
        "surface/ScriptedAction": (
            "box", ["surface", "ScriptedAction", "statuses: RUNNING,SUCCESS"]),
        "Timeout/seconds: 10": ("hexagon", ["Timeout", "seconds: 10"]),
        "approach/SubTree Approach": ("folder", ["approach", "SubTree Approach", "speed: 0.5"]),
        "ScriptedAction/statuses: RUNNING,SUCCESS": (
            "box", ["ScriptedAction", "statuses: RUNNING,SUCCESS"]),
    }
    assert {key: (shape, lines) for key, (shape, lines, _) in nodes.items()} == expected


def test_edges_carry_no_labels_and_the_subtree_call_is_dashed(svg):
    edges = groups(svg, "edge")
    assert len(edges) == 7  # 5 in Demo, 1 in Main, the SubTree call
    assert all(e.find(SVG + "text") is None for e in edges)
    dashed = [e for e in edges if e.find(SVG + "path").get("stroke-dasharray")]
    assert len(dashed) == 1


def test_children_are_drawn_in_tick_order(svg):
    x = {key: centre for key, (_, _, centre) in nodes_by_label(svg).items()}
    assert x["guarded/ReactiveSequence"] < x["surface/ScriptedAction"]
    assert x["battery_ok/ScriptedCondition"] < x["Timeout/seconds: 1.0"]
