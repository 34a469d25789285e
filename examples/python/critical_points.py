# %% [markdown]
# # Critical points of a planar sample, exactly
#
# A notebook-style script (cells marked `# %%`: run it whole, or cell by cell in an editor that
# understands the markers). It samples an ellipse, computes every critical point of the distance
# function with FlowCert, and plots them by index when matplotlib is installed.
#
#     PYTHONPATH=<build>/python /usr/bin/python3 examples/python/critical_points.py [FILE] [--save OUT.png]
#
# FILE: a point file to load instead of the sample (the formats of `flowcert critical`).

# %%
import sys
from collections import Counter

import numpy as np

import flowcert

args = [a for a in sys.argv[1:] if not a.startswith("--")]
save = sys.argv[sys.argv.index("--save") + 1] if "--save" in sys.argv else None
if save in args:
    args.remove(save)

# %% A planar sample: points on the ellipse x^2/4 + y^2 = 1 (or a file)
if args:
    sample = flowcert.read_points(args[0])
else:
    rng = np.random.default_rng(1)
    t = np.sort(rng.uniform(0, 2 * np.pi, 80))
    sample = flowcert.points(np.column_stack([2 * np.cos(t), np.sin(t)]))
print(sample)

# %% Every critical point, with its index, exactly
cp = flowcert.critical_points(sample)
counts = Counter(int(k) for k in cp.index)
print("critical points by index:", dict(sorted(counts.items())))
print("Morse relation holds:", cp.summary["morse_relation_holds"],
      "| general position:", cp.summary["general_position"])
(first_max, *_) = cp.of_index(2) or [None]
if first_max is not None:
    print("a maximum at", cp.exact_strings[first_max], "(exact), h =", cp.height_strings[first_max])

# %% Plot (matplotlib, if installed)
try:
    import matplotlib
    if save:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: skipping the plot")
else:
    fig, ax = plt.subplots(figsize=(7, 4))
    xy = sample.coordinates
    ax.plot(xy[:, 0], xy[:, 1], ".", color="black", label="sites (index 0)")
    for k, colour in ((1, "tab:blue"), (2, "tab:red")):
        chosen = cp.of_index(k)
        ax.plot(cp.coordinates[chosen, 0], cp.coordinates[chosen, 1], "o", color=colour, ms=4,
                label=f"index {k} ({len(chosen)})")
    ax.set_aspect("equal")
    ax.legend(loc="upper right", fontsize="small")
    ax.set_title("critical points of the distance function (computed exactly)")
    if save:
        fig.savefig(save, dpi=120)
        print("wrote", save)
    else:
        plt.show()
