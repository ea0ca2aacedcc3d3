"""Work-precision figure of the contact scene by ensembles: per integrator
setting, the distributions of the target's |h| across the tow line at the
end of the tow and of the peak net tension (each run a dot, the mean and
one standard deviation as a bar) against CPU time per simulated second, with
the reference ensemble's mean +- 2 standard errors as a band.

Reads out/iod_precision.csv (written by `cargo run --release --example
bench_iod_precision -- --csv out/iod_precision.csv`), writes
out/iod_precision.png.
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src = Path(sys.argv[1] if len(sys.argv) > 1 else "out/iod_precision.csv")
rows = [r for r in csv.DictReader(src.open()) if r["failed"] == "false"]
if not rows:
    sys.exit(f"{src}: no completed runs")
cases = defaultdict(list)
for r in rows:
    cases[r["case"]].append(r)
reference = next(c for c in cases if "reference" in c)

fig, axes = plt.subplots(1, 2, figsize=(13, 5))
for ax, column, label in zip(axes, ["h_end_n_m_s", "peak_tension_n"], ["|h| across the tow line at the end [N m s]", "peak net tension [N]"]):
    ref = np.array([float(r[column]) for r in cases[reference]])
    half = 2.0 * ref.std(ddof=1) / np.sqrt(len(ref))
    ax.axhspan(ref.mean() - half, ref.mean() + half, color="grey", alpha=0.25, label="reference mean +- 2 s.e.")
    for case, rs in cases.items():
        cpu = sum(float(r["cpu_s"]) for r in rs) / sum(float(r["sim_s"]) for r in rs)
        x = np.array([float(r[column]) for r in rs])
        (dots,) = ax.semilogx([cpu] * len(x), x, "o", ms=3, alpha=0.5)
        ax.errorbar([cpu], [x.mean()], yerr=[x.std(ddof=1)], fmt="s", color=dots.get_color(), capsize=4, label=case)
    ax.axvline(1.0, color="grey", lw=0.5)
    ax.set_xlabel("CPU time per simulated second [s] (1 = real time)")
    ax.set_ylabel(label)
    ax.grid(True, which="both", lw=0.3)
axes[0].legend(fontsize=7)
n = len(cases[reference])
fig.suptitle(f"IOD capture and tow: work vs precision by ensembles ({n} runs per setting, knots shot 1e-9 k m apart)")
out = src.with_suffix(".png")
fig.savefig(out, dpi=120, bbox_inches="tight")
print(f"wrote {out}")
