#!/usr/bin/env python3
"""Draws the sampling map `flowcert diagnose SCAN --map map.ply` writes: three orthographic views of
the sample, each point coloured as the map colours it (green: estimated eps <= 0.05, light green
<= 0.14, yellow <= 1/5, orange > 1/5, red a hole, magenta: certainly no noise-free 1/5-sample).

    flowcert diagnose kitten.xyz --sampling-only --map map.ply
    python3 examples/scans/plot_sampling_map.py map.ply map.png

Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib)."""
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as missing:
    sys.exit(f"plot_sampling_map: needs numpy and matplotlib ({missing}); the map itself opens in MeshLab or ParaView")


def read_map(path):
    """The vertex element of an ASCII PLY map: a dict of columns by property name."""
    with open(path) as f:
        if f.readline().strip() != "ply":
            sys.exit(f"{path}: not a PLY file")
        names, count = [], None
        for line in f:
            words = line.split()
            if words[:2] == ["element", "vertex"]:
                count = int(words[2])
            elif words and words[0] == "property" and count is not None and len(words) == 3:
                names.append(words[2])
            elif words == ["end_header"]:
                break
        rows = np.loadtxt(f, max_rows=count, ndmin=2)
    return {name: rows[:, i] for i, name in enumerate(names)}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    columns = read_map(sys.argv[1])
    xyz = np.column_stack([columns["x"], columns["y"], columns["z"]])
    colour = np.column_stack([columns["red"], columns["green"], columns["blue"]]) / 255.0
    estimate = columns["eps_estimate"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.4))
    for ax, (i, j), title in zip(axes, [(0, 1), (0, 2), (1, 2)], ["x-y", "x-z", "y-z"]):
        depth = xyz[:, 3 - i - j]
        order = np.argsort(depth)  # nearer points drawn last
        ax.scatter(xyz[order, i], xyz[order, j], c=colour[order], s=4, linewidths=0)
        ax.set_aspect("equal")
        ax.set_title(title)
        ax.set_xticks([])
        ax.set_yticks([])
    finite = estimate[estimate >= 0]
    beyond = int(np.sum((estimate > 0.2) | (estimate < 0)))
    fig.suptitle(f"{sys.argv[1]}: {len(estimate)} points, estimated eps median {np.median(finite):.3g}, "
                 f"> 1/5 at {beyond} (green <= 0.05, light green <= 0.14, yellow <= 1/5, orange > 1/5, "
                 f"red hole, magenta certainly > 1/5)", fontsize=10)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=60)


if __name__ == "__main__":
    main()
