"""Homology of meshes whose topology is known: a torus (1, 2, 1), an octahedron (a sphere,
(1, 0, 1)), and the CLI's answer on a mesh file."""

import numpy as np

import flowcert


def torus_mesh(n=6, m=5, R=2.0, r=0.7):
    """An n x m grid on the torus, each square cut into two triangles."""
    u, v = np.meshgrid(np.arange(n) * 2 * np.pi / n, np.arange(m) * 2 * np.pi / m, indexing="ij")
    vertices = np.stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1)
    index = lambda i, j: (i % n) * m + (j % m)
    faces = []
    for i in range(n):
        for j in range(m):
            faces.append([index(i, j), index(i + 1, j), index(i + 1, j + 1)])
            faces.append([index(i, j), index(i + 1, j + 1), index(i, j + 1)])
    return vertices.reshape(-1, 3), faces


def test_torus_has_betti_numbers_1_2_1():
    vertices, faces = torus_mesh()
    h = flowcert.homology(vertices, faces)
    assert h["betti"]["Z2"] == [1, 2, 1] and h["betti"]["Z3"] == [1, 2, 1]
    assert h["euler_characteristic"] == 0
    assert h["f_vector"] == [30, 90, 60]
    assert h["genus"] == 1 and h["is_closed"] and h["orientable"]


def test_octahedron_is_a_sphere():
    vertices = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
    faces = [[a, b, c] for a in (0, 1) for b in (2, 3) for c in (4, 5)]
    h = flowcert.homology(vertices, faces)
    assert h["betti"]["Z2"] == [1, 0, 1] and h["euler_characteristic"] == 2


def test_mesh_file_equals_the_cli(cli, source_dir):
    path = str(source_dir / "tests" / "data" / "eight.off")
    assert flowcert.homology(path) == cli.json("homology", path, "--json", "-", "--quiet")
