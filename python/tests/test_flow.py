"""Flow lines against the geometry of a triangle and against `flowcert flow --json`."""

from fractions import Fraction

import numpy as np

import flowcert

TRIANGLE = [[0, 0], [4, 0], [2, 3]]  # acute: maximum at the circumcenter (2, 5/6)


def test_flow_on_the_symmetry_axis_climbs_to_the_circumcenter():
    # (2, 1/2) is equidistant from (0,0) and (4,0): the flow moves away from their midpoint
    # (2, 0) along x = 2 and stops at the maximum (2, 5/6), never anywhere else.
    line = flowcert.flow(flowcert.points(TRIANGLE), ["2", "1/2"])
    assert line.end == "critical-point" and line.critical_index == 2
    assert line.pieces[0]["start"] == (Fraction(2), Fraction(1, 2))
    assert line.pieces[-1]["end"] == (Fraction(2), Fraction(5, 6))
    assert all(piece["start"][0] == 2 for piece in line.pieces)
    assert line.polyline[0].tolist() == [2.0, 0.5] and line.polyline[-1].tolist() == [2.0, 5 / 6]


def test_flow_below_the_hull_leaves_to_infinity():
    line = flowcert.flow(flowcert.points(TRIANGLE), [2, -1])
    assert line.end == "infinity"
    assert line.pieces[-1]["end"] is None


def test_flow_document_equals_the_cli(cli, write_points):
    rng = np.random.default_rng(3)
    rows = rng.random((40, 2))
    path = write_points([[repr(v) for v in row] for row in rows])
    start = ["0.43", "1/3"]
    line = flowcert.flow(flowcert.read_points(path), start)
    assert line.document == cli.json("flow", path, "--from", ",".join(start), "--json", "-")
    # a float start is the rational it is: Fraction(0.43), not 43/100
    exact = flowcert.flow(flowcert.read_points(path), [0.43, Fraction(1, 3)])
    assert exact.pieces[0]["start"] == (Fraction(0.43), Fraction(1, 3))
