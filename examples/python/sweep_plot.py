"""The small-angle sweep from Python: the theory's error against the launch
angle for both angle laws of the 6-DOF's static moment, drawn with
matplotlib when it is installed (else printed).

    pip install ./crates/python      # once; matplotlib optional
    python examples/python/sweep_plot.py [OUT.png]
"""

import sys
from pathlib import Path

import numpy as np

import tricyclic_compare as tc

ROOT = Path(__file__).resolve().parents[2]


def main() -> int:
    points = tc.sweep(ROOT / "sweeps" / "small_angle.toml")
    alpha0 = points["initial.alpha_deg"]
    laws = points["sixdof.angle_law"]
    rel = points["exact_rel_max"]
    curves = {law: (alpha0[laws == law], 100 * rel[laws == law]) for law in sorted(set(laws))}
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        for law, (a, r) in curves.items():
            print(law)
            for x, y in zip(a, r):
                print(f"  alpha0 {x:5.1f} deg  rel_max {y:7.3f} %")
        print("(pip install matplotlib to draw it)")
        return 0
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for law, (a, r) in curves.items():
        ax.plot(a, r, marker="o", ms=3, label=law)
    ax.set_xlabel("alpha0 (deg)")
    ax.set_ylabel("rel_max of the exact theory (%)")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(title="6-DOF angle law")
    ax.set_title("Table I vehicle, gravity off: where the small-angle theory stops")
    out = sys.argv[1] if len(sys.argv) > 1 else "small_angle.png"
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print(f"{out}: {len(alpha0)} points, largest rel_max {np.nanmax(rel) * 100:.2f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
