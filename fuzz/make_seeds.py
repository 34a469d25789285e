#!/usr/bin/env python3
"""Writes the seed corpora fuzz/corpus/<target>/ (run from anywhere; overwrites the seeds).

Text targets get small valid and invalid files; the generated-input targets (kernel,
critical_2d, critical_3d, flow, stable) get byte strings laid out as degenerate_sites.cpp decodes them:
header (bit 0 exact, bit 1 weighted, bits 2-3 scale class, bits 4-5 offset class), scale and
offset parameter bytes, radius byte, count byte, then per site an operation byte
(0/1 lattice, 2 circle/sphere, 3 repeat, 4 ulp copy, 5 on a line, 6 on a plane, 7 magnitude)
with its parameter bytes (and a weight byte when weighted).
"""
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# ---- fuzz_points: flags byte (bits: 0-1 dimension 0/2/3/0, 2 weighted, 3 exact, 4 dedupe) ----
points = {
    "xyz2": (0x00, "0 0\n1 0\n0 1\n1 1\n"),
    "csv3": (0x00, "1,2,3\n4,5,6\n7,8,9.5\n-1,0,2e3\n"),
    "exact_circle": (0x08, "3/5 4/5\n-4/5 3/5\n1 0\n0 -1\n"),
    "weighted": (0x04, "0 0 1\n1 0 0.5\n0 1 -2\n"),
    "weighted_exact3": (0x0E, "0 0 0 1/3\n1 0 0 0\n0 1 0 2\n0 0 1 -1/7\n"),
    "off": (0x00, "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n"),
    "off_one_line": (0x08, "OFF 3 0 0\n1e300 0 0\n0 1e-300 0\n0 0 1\n"),
    "dedupe_comments": (0x10, "# comment\n1 1\n1 1\n2 2 # tail\n\n3 1.0\n"),
    "magnitudes_exact": (0x09, "1e-300 2.5e300\n-0.000001 7/3\n+5 -5e+2\n"),
    "subnormal": (0x00, "4.9406564584124654e-324 0\n0 1\n2.2250738585072009e-308 3\n"),
    "forced_dim3": (0x02, "1 2 3\n3 2 1\n"),
    "bad_nan": (0x00, "nan 1\n"),
    "bad_zero_den": (0x08, "1/0 2\n"),
    "bad_mixed": (0x00, "1 2\n3\n"),
    "bad_off_count": (0x00, "OFF\n-1 0 0\n"),
    "duplicate": (0x00, "1 2\n1 2\n"),
}
for name, (flags, text) in points.items():
    write("points", name, bytes([flags]) + text.encode())

# ---- fuzz_mesh / fuzz_homology: format byte (0 off, 1 ply, 2 json) ----
meshes = {
    "tetra_boundary.off": (0, "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n"),
    "square_coff.off": (0, "COFF\n4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n4 0 1 2 3\n"),
    "dup_vertex.off": (0, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n3 0 1 2\n3 3 1 2\n"),
    "exact.off": (0, "OFF\n3 1 0\n1/3 0 0\n0 2/7 0\n0 0 1e-5\n3 0 1 2\n"),
    "triangle.ply": (1, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
    "circle.json": (2, '{"vertices": [[0,0],[1,0],[0,1]], "simplices": [[0,1],[1,2],[2,0]]}'),
    "solid_tetra.json": (2, '{"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "simplices": [[0,1,2,3]]}'),
    "points_only.json": (2, '{"vertices": [["1/2", 0], [0, 1]], "simplices": [[0], [1]]}'),
    "empty.json": (2, '{"vertices": [], "simplices": []}'),
    "bad_index.off": (0, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
}
data_dir = os.path.join(HERE, "..", "tests", "data")
for f in sorted(os.listdir(data_dir)):
    if f.endswith(".off") and os.path.getsize(os.path.join(data_dir, f)) < 4000:
        meshes[f] = (0, open(os.path.join(data_dir, f)).read())
for name, (fmt, text) in meshes.items():
    for target in ("mesh", "homology"):
        write(target, name.replace(".", "_"), bytes([fmt]) + text.encode())

# ---- generated site sets ----
rng = random.Random(8)


def sites(header, params, radius, ops):
    out = bytes([header]) + bytes(params) + bytes([radius, len(ops)])
    for op in ops:
        out += bytes(op)
    return out


def lattice(dim, weighted=False):
    return [0] + [rng.randrange(7) for _ in range(dim)] + ([rng.randrange(8) for _ in range(2)] if weighted else [])


def family(dim):
    fam = {}
    fam["lattice"] = sites(0x00, [], 0, [lattice(dim) for _ in range(14)])
    fam["lattice_exact"] = sites(0x01, [], 0, [lattice(dim) for _ in range(10)])
    circle = [[2] + [rng.randrange(256) for _ in range(4)] for _ in range(10)]
    fam["pythagorean_exact"] = sites(0x01, [], 4, circle)
    fam["pythagorean_double"] = sites(0x00, [], 4, circle)
    fam["weighted_exact"] = sites(0x03, [], 2, [lattice(dim, True) for _ in range(10)])
    fam["weighted_double"] = sites(0x02, [], 2, [lattice(dim, True) for _ in range(10)])
    fam["tiny_1e-300"] = sites(0x04, [0], 0, [lattice(dim) for _ in range(8)])
    fam["huge_1e300"] = sites(0x04, [255], 0, [lattice(dim) for _ in range(8)])
    fam["offset_2p52"] = sites(0x20, [rng.randrange(256) for _ in range(dim)], 0, [lattice(dim) for _ in range(8)])
    fam["ulp_copies"] = sites(0x00, [], 0, [lattice(dim) for _ in range(dim + 1)] +
                              [[4] + [rng.randrange(256) for _ in range(dim + 1)] for _ in range(5)])
    fam["collinear"] = sites(0x01, [], 0, [lattice(dim) for _ in range(2)] +
                             [[5, 0, 1, rng.randrange(6)] for _ in range(5)] + [lattice(dim)])
    fam["coplanar"] = sites(0x01, [], 0, [lattice(dim) for _ in range(3)] +
                            [[6, 0, 1, 2] + [rng.randrange(256) for _ in range(4)] for _ in range(5)] + [lattice(dim)])
    fam["mixed_magnitudes"] = sites(0x00, [], 0, [lattice(dim) for _ in range(dim + 1)] +
                                    [[7, rng.randrange(256)] + [rng.randrange(7) for _ in range(dim)] for _ in range(4)])
    fam["repeats_weighted"] = sites(0x03, [], 1, [lattice(dim, True) for _ in range(5)] +
                                    [[3, rng.randrange(5), 1, rng.randrange(8)] for _ in range(4)])
    fam["non_dyadic"] = sites(0x0C, [3], 0, [lattice(dim) for _ in range(9)])
    return fam


for dim, target in ((2, "critical_2d"), (3, "critical_3d")):
    for name, data in family(dim).items():
        write(target, name, data)
for dim in (2, 3):
    for name, data in family(dim).items():
        write("kernel", f"{name}_{dim}d", bytes([dim - 2]) + data + bytes(rng.randrange(256) for _ in range(40)))
for dim in (2, 3):
    for name, data in family(dim).items():
        write("flow", f"{name}_{dim}d", bytes([dim - 2]) + data + bytes(rng.randrange(256) for _ in range(24)))
# stable: planar, unweighted (fuzz_stable decodes with weights off, so the weighted families are
# left out), then probe bytes: per round three site bytes and three weight fractions.
for name, data in family(2).items():
    if "weighted" not in name:
        write("stable", name, data + bytes(rng.randrange(256) for _ in range(27)))
# stable_3d: unweighted 3D families, then the rejection bytes (a cell, a subset of its sites)
# and the probe rounds.
for name, data in family(3).items():
    if "weighted" not in name:
        write("stable_3d", name, data + bytes(rng.randrange(256) for _ in range(20)))
# unstable, reconstruct, wrap: a choice byte (bit 0: R³; reconstruct: bit 1 core, bit 2 --force,
# bits 3-7 the output format; wrap: bit 1 original, bit 2 simulated infinity, bits 3-7 the
# format, then the sphere-point count byte), then an unweighted family.
for dim in (2, 3):
    for name, data in family(dim).items():
        if "weighted" in name:
            continue
        write("unstable", f"{name}_{dim}d", bytes([dim - 2]) + data + bytes(rng.randrange(256) for _ in range(8)))
        choice = (dim - 2) | (rng.randrange(4) << 1) | (rng.randrange(3) << 3)
        write("reconstruct", f"{name}_{dim}d", bytes([choice]) + data)
        write("wrap", f"{name}_{dim}d", bytes([choice, rng.randrange(256)]) + data)
# certify: surface byte, count byte, then per point a patch byte, two parameter bytes and the
# offset bytes; theorem_check: two check bytes, a curve byte, then the same points.
for k in range(24):
    write("certify", f"random_{k:02d}", bytes(rng.randrange(256) for _ in range(80)))
for k in range(80):  # one seed per check of the registry (index k modulo its size)
    write("theorem_check", f"check_{k:02d}", bytes([0, k]) + bytes(rng.randrange(256) for _ in range(60)))
