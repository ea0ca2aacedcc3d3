#!/usr/bin/env python3
"""Run the FMU's default scene (`iod`) through fmpy and write `out/demo.csv`
plus PNG plots of the tether tension, the chaser-target distance and the
target body rates. Usage: `python examples/demo.py [STOP_TIME_S]` (default 10 s).
The FMU is `target/fmu/tethernet.fmu` (`make fmu`) or `$TETHERNET_FMU`."""

import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu, write_csv  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = os.environ.get("TETHERNET_FMU", str(ROOT / "target" / "fmu" / "tethernet.fmu"))
OUT = ROOT / "out"


def main():
    stop_s = float(sys.argv[1]) if len(sys.argv) > 1 else 10.0
    md = read_model_description(FMU)
    scene = next(v.start for v in md.modelVariables if v.name == "scene")
    outputs = ["tether.tension", "tether.tension_max", "net.tension_max", "rel.distance"]
    outputs += [f"target.omega_body[{i}]" for i in (1, 2, 3)]
    outputs += [f"energy.{e}" for e in ("kinetic", "elastic", "potential", "dissipated", "external_work")]
    res = simulate_fmu(FMU, stop_time=stop_s, output_interval=0.01, output=outputs)
    OUT.mkdir(exist_ok=True)
    write_csv(str(OUT / "demo.csv"), res)
    t = res["time"]

    def plot(name, ylabel, series):
        fig, ax = plt.subplots(figsize=(8, 4))
        for label, y in series:
            ax.plot(t, y, label=label)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(ylabel)
        ax.set_title(f"tethernet, scene `{scene}`")
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(OUT / name, dpi=100)
        plt.close(fig)

    plot("tension.png", "tension [N]", [("tether at chaser", res["tether.tension"]), ("net max", res["net.tension_max"])])
    plot("distance.png", "distance [m]", [("target from chaser", res["rel.distance"])])
    deg = 180.0 / np.pi
    plot(
        "target_rates.png",
        "target body rate [deg/s]",
        [(f"omega_{a}", res[f"target.omega_body[{i}]"] * deg) for i, a in zip((1, 2, 3), "xyz")],
    )
    for n in outputs:
        assert np.all(np.isfinite(res[n])), f"{n} is not finite"
    print(f"scene {scene}: {stop_s} s -> {OUT / 'demo.csv'}, tension.png, distance.png, target_rates.png")


if __name__ == "__main__":
    main()
