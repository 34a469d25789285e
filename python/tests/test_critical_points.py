"""Critical points against facts known without FlowCert, and against the CLI on the same input."""

from fractions import Fraction

import numpy as np

import flowcert


def test_acute_triangle_has_three_minima_three_saddles_and_the_circumcenter_as_maximum():
    # (0,0), (4,0), (2,3): acute, so every edge is Gabriel (a saddle at its midpoint) and the
    # circumcenter (2, 5/6) -- equidistant: 2^2 + (5/6)^2 = (3 - 5/6)^2 = 169/36 -- is the maximum.
    cp = flowcert.critical_points(flowcert.points([[0, 0], [4, 0], [2, 3]]))
    assert cp.summary["critical_counts"] == [3, 3, 1]
    assert cp.summary["morse_relation_holds"] and cp.summary["general_position"]
    found = {(int(k), xy, h) for k, xy, h in zip(cp.index, cp.exact, cp.height)}
    F = Fraction
    assert found == {
        (0, (F(0), F(0)), F(0)), (0, (F(4), F(0)), F(0)), (0, (F(2), F(3)), F(0)),
        (1, (F(2), F(0)), F(4)), (1, (F(1), F(3, 2)), F(13, 4)), (1, (F(3), F(3, 2)), F(13, 4)),
        (2, (F(2), F(5, 6)), F(169, 36)),
    }
    assert all(isinstance(c, Fraction) for xy in cp.exact for c in xy)
    # the float64 array holds the nearest doubles of the exact values
    assert cp.coordinates.dtype == np.float64 and cp.coordinates.shape == (7, 2)
    for row, xy in zip(cp.coordinates, cp.exact):
        assert tuple(row) == tuple(float(c) for c in xy)


def test_obtuse_triangle_has_no_maximum():
    # (0,0), (4,0), (2,1): the long edge is not Gabriel ((2,1) is closer to its midpoint than its
    # ends), the circumcenter lies outside: c = (3, 2, 0), saddles at (1, 1/2) and (3, 1/2).
    cp = flowcert.critical_points(flowcert.points([[0, 0], [4, 0], [2, 1]]))
    assert cp.summary["critical_counts"] == [3, 2, 0]
    saddles = sorted(cp.exact[i] for i in cp.of_index(1))
    assert saddles == [(Fraction(1), Fraction(1, 2)), (Fraction(3), Fraction(1, 2))]
    assert [cp.height[i] for i in cp.of_index(1)] == [Fraction(5, 4)] * 2


def test_equilateral_triangle_of_doubles_has_its_exact_circumcenter_as_maximum():
    # The doubles are analysed exactly: the maximum is the circumcenter of the three rationals
    # the doubles are, solved here with Fractions (|z - a|^2 = |z - b|^2 = |z - c|^2).
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, np.sqrt(3.0) / 2]])
    cp = flowcert.critical_points(xy)
    assert cp.summary["critical_counts"] == [3, 3, 1]
    (a, b, c) = [tuple(Fraction(float(v)) for v in row) for row in xy]
    # 2 (b - a) . z = |b|^2 - |a|^2,  2 (c - a) . z = |c|^2 - |a|^2
    m = [[2 * (b[0] - a[0]), 2 * (b[1] - a[1])], [2 * (c[0] - a[0]), 2 * (c[1] - a[1])]]
    r = [b[0] ** 2 + b[1] ** 2 - a[0] ** 2 - a[1] ** 2, c[0] ** 2 + c[1] ** 2 - a[0] ** 2 - a[1] ** 2]
    det = m[0][0] * m[1][1] - m[0][1] * m[1][0]
    z = ((r[0] * m[1][1] - m[0][1] * r[1]) / det, (m[0][0] * r[1] - m[1][0] * r[0]) / det)
    (maximum,) = cp.of_index(2)
    assert cp.exact[maximum] == z
    assert cp.height[maximum] == (z[0] - a[0]) ** 2 + (z[1] - a[1]) ** 2
    assert cp.exact[maximum][0] == Fraction(1, 2)


def test_summary_and_exact_listing_equal_the_cli_on_the_same_file(cli, write_points):
    rng = np.random.default_rng(7)
    rows = rng.random((60, 3))
    path = write_points([[repr(v) for v in row] for row in rows])
    cp = flowcert.critical_points(flowcert.read_points(path))
    assert cp.summary == cli.json("critical", path, "--json", "-")
    listing = [line.split("\t") for line in cli.run("critical", path, "--list", "-").stdout.splitlines()
               if not line.startswith("#")]
    assert len(listing) == len(cp)
    for (index, ids, coords, h), k, simplex, strings, h_text in zip(
            listing, cp.index, cp.simplices, cp.exact_strings, cp.height_strings):
        assert int(index) == k
        assert [int(i) for i in ids.split(",")] == list(simplex)
        assert tuple(coords.split(" ")) == strings
        assert h == h_text
    # the array path reads the same doubles
    assert flowcert.critical_points(rows).exact == cp.exact


def test_weighted_points_equal_the_cli(cli, write_points):
    rows = [[0, 0, "0.5"], [4, 0, 0], [2, 3, "1/4"], [2, 1, 0]]
    path = write_points(rows)
    from_file = flowcert.critical_points(flowcert.read_points(path, weighted=True, exact_input=True))
    assert from_file.summary == cli.json("critical", path, "--weighted", "--exact-input", "--json", "-")
    in_memory = flowcert.critical_points(flowcert.points([r[:2] for r in rows], weights=[r[2] for r in rows]))
    assert in_memory.exact == from_file.exact and in_memory.height == from_file.height
    assert in_memory.summary["weighted"] and in_memory.summary["arithmetic"] == "exact-rational"


def test_point_set_reports_what_it_read(write_points):
    p = flowcert.points([["1/3", 0], [1, 0], [0, 1]])
    assert p.arithmetic == "exact-rational" and p.dimension == 2 and len(p) == 3
    assert p.exact_coordinates()[0] == (Fraction(1, 3), Fraction(0))
    q = flowcert.points(np.array([[0.1, 0.0, 0.0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]))
    assert q.arithmetic == "double-input" and q.dimension == 3
    assert q.exact_coordinates()[0][0] == Fraction(0.1)  # the double, not 1/10
    assert q.coordinates[0, 0] == 0.1
    # rows of Python floats are doubles too; ints and strings alone are exact
    assert flowcert.points([[0.1, 0], [1, 0], [0, 1]]).arithmetic == "double-input"
    assert flowcert.points([[1, 0], [0, 1], [0, 0]]).arithmetic == "exact-rational"


def test_regular_tetrahedron_has_its_center_as_maximum():
    # (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1): every edge and face is Gabriel, c = (4, 6, 4, 1);
    # saddles at the edge midpoints (h = 2), the face centroids (h = 8/3), the maximum at 0 (h = 3).
    sites = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
    cp = flowcert.critical_points(sites)
    assert cp.summary["critical_counts"] == [4, 6, 4, 1] and cp.summary["euler_sum"] == 1
    F = Fraction
    midpoints = {tuple(F(a + b, 2) for a, b in zip(p, q)) for i, p in enumerate(sites) for q in sites[i + 1:]}
    assert {cp.exact[i] for i in cp.of_index(1)} == midpoints
    assert {cp.height[i] for i in cp.of_index(1)} == {F(2)}
    centroids = {tuple(F(sum(c), 3) for c in zip(*[s for s in sites if s != skip])) for skip in sites}
    assert {cp.exact[i] for i in cp.of_index(2)} == centroids
    assert {cp.height[i] for i in cp.of_index(2)} == {F(8, 3)}
    (maximum,) = cp.of_index(3)
    assert cp.exact[maximum] == (0, 0, 0) and cp.height[maximum] == 3
