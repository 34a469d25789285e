"""Reconstruct, the core and Wrap on a certified ellipse sample: the results are the CLI's, and
Reconstruct's curve is a closed curve (Betti numbers (1, 1)), as an ellipse is."""

import json
from fractions import Fraction

import numpy as np
import pytest

import flowcert

ELLIPSE = "ellipse:a=2,b=1"


@pytest.fixture(scope="module")
def ellipse(tmp_path_factory, cli):
    path = tmp_path_factory.mktemp("ellipse") / "e.xy"
    cli.run("sample", "--surface", ELLIPSE, "--eps", "0.1", "-o", path, "--quiet")
    return str(path)


def exact_vertices(document):
    return [tuple(Fraction(c) for c in v) for v in document["vertices"]]


def test_reconstruct_gives_a_closed_curve_equal_to_the_cli(cli, ellipse, tmp_path):
    result = flowcert.reconstruct(ellipse)
    surface = result.summary["surface"]
    assert surface["closed_curve"] and surface["betti"] == [1, 1]
    out = tmp_path / "sigma.json"
    assert result.summary == cli.json("reconstruct", ellipse, "-o", out, "--json", "-")
    written = json.loads(out.read_text())
    assert result.mesh.vertices_exact == exact_vertices(written)
    edges = sorted(tuple(s) for s in written["simplices"] if len(s) == 2)
    assert sorted(map(tuple, result.mesh.edges.tolist())) == edges
    # every vertex of a closed curve lies on exactly two edges
    assert np.all(np.bincount(result.mesh.edges.ravel()) == 2)
    assert result.mesh.vertices.shape == (len(result.mesh.vertices_exact), 2)
    assert result.volume.triangles.shape[1] == 3 and len(result.volume.triangles) > 0
    # its homology, computed again from the mesh, is the summary's
    assert flowcert.homology(result.mesh)["betti"]["Z2"] == surface["betti"]


def test_core_equals_the_cli(cli, ellipse, tmp_path):
    result = flowcert.core(ellipse)
    out = tmp_path / "core.json"
    assert result.summary == cli.json("core", ellipse, "-o", out, "--json", "-")
    assert result.mesh.vertices_exact == exact_vertices(json.loads(out.read_text()))
    assert result.summary["betti"] == [1, 0]  # the core of a convex curve is a tree


def test_wrap_equals_the_cli(cli, ellipse, tmp_path):
    result = flowcert.wrap(ellipse, surface=ELLIPSE)
    out = tmp_path / "wrap.json"
    document = cli.json("wrap", ellipse, "--surface", ELLIPSE, "-o", out, "--json", "-")
    del document["output_mesh"]["file"]
    assert result.summary == document
    assert result.mesh.vertices_exact == exact_vertices(json.loads(out.read_text()))
    assert len(result.mesh.triangles) == result.summary["output_mesh"]["f_vector"][2]


def test_points_given_in_memory_give_the_same_reconstruction(ellipse):
    from_file = flowcert.reconstruct(ellipse)
    array = flowcert.read_points(ellipse).coordinates
    in_memory = flowcert.reconstruct(array)
    assert in_memory.mesh.vertices_exact == from_file.mesh.vertices_exact
    assert in_memory.summary["surface"] == from_file.summary["surface"]


def test_the_oriented_poles_rule_is_refused_in_the_plane_with_the_cli_message(cli, ellipse):
    with pytest.raises(flowcert.InputError) as error:
        flowcert.reconstruct(ellipse, separate="oriented-poles")
    assert "--separate oriented-poles: samples in R³ only" in str(error.value)
    assert str(error.value) == cli.error("reconstruct", ellipse, "--separate", "oriented-poles")
    with pytest.raises(flowcert.InputError):
        flowcert.core(ellipse, separate="guess")
