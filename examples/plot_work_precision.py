"""Work-precision figure of the deploy benchmark: corner error at t = 0.5 s
against CPU time per simulated second, one line per integrator.

Reads out/work_precision.csv (written by `cargo run --release --example
bench_deploy -- --csv out/work_precision.csv`), writes out/work_precision.png.
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src = Path(sys.argv[1] if len(sys.argv) > 1 else "out/work_precision.csv")
rows = list(csv.DictReader(src.open()))
if not rows:
    sys.exit(f"{src}: no rows")

fig, axes = plt.subplots(1, 2, figsize=(13, 5), sharey=True)
for ax, column, when in zip(axes, ["corner_err_0p3_m", "corner_err_m"], ["0.3", "0.5"]):
    by_method = defaultdict(list)
    for r in rows:
        by_method[r["case"].split()[0]].append((float(r["cpu_s_per_sim_s"]), max(float(r[column]), 1e-12), r["case"]))
    for method, pts in sorted(by_method.items()):
        pts.sort()
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=method)
        for cpu, err, case in pts:
            ax.annotate(case.split(" ", 1)[1], (cpu, err), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.axvline(1.0, color="grey", lw=0.5)
    ax.set_xlabel("CPU time per simulated second [s] (1 = real time)")
    ax.set_title(f"corner error at t = {when} s vs the scipy reference")
    ax.grid(True, which="both", lw=0.3)
axes[0].set_ylabel("max corner (bullet) position error [m]")
axes[0].legend()
fig.suptitle("deploy preset (121 knots, 220 threads, 4 bullets): work vs precision")
out = src.with_suffix(".png")
fig.savefig(out, dpi=120, bbox_inches="tight")
print(f"wrote {out}")
