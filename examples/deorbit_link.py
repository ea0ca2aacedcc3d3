#!/usr/bin/env python3
"""Fixed point against the net link in the de-orbit burn (paper sections
3.1 and 4.1): the same stack, target tumbling at [1, -5, 1] deg/s, held
either by the tether fixed to its rear face (examples/scenes/deorbit_tumbling.toml)
or by the closed net (examples/scenes/deorbit_net.toml: the net shot 9 m
short of it, the ring closed by the host after impact, the tether to the
net centre), both under the tethernet_gnc controller (fmpy master of
examples/deorbit_cosim.py). Prints and plots (out/deorbit_link.png) the
target's angular momentum across the tow line and its rates through the
burn: the tail wagging of the fixed point, the net's friction damping it.

  python examples/deorbit_link.py [--burn 300]
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import deorbit_cosim as dc  # noqa: E402

ROOT = dc.ROOT
SCENES = ROOT / "examples" / "scenes"
H_S = 0.1
START_S = 60.0
CLOSE_DELAY_S = 0.5  # after impact
WINCH_M_S = 2.0  # winch speed
REEL_M = 10.0  # of each 12 m span: a ring of 8 m around the 3 m cube's 12 m girth
STALL_N = 50.0  # the winches wait while the ring tension is above this
RECORD = ["target.h_tow_cross", "target.h_tow_axial", "contact.count", "net.tension_max"]
RECORD += [f"target.omega_body[{k}]" for k in (1, 2, 3)]


class Closing:
    """The IOD host law (examples/iod_capture.py): after impact, reel the four winches."""

    def __init__(self):
        self.t_impact, self.reeled = None, 0.0

    def __call__(self, t, plant):
        if self.t_impact is None:
            if plant.slave.getBoolean(plant.vr(["contact.impact"]))[0]:
                self.t_impact = t
            return
        if t < self.t_impact + CLOSE_DELAY_S or self.reeled >= REEL_M:
            return
        if plant.get(["net.closing_tension_max"])["net.closing_tension_max"] < STALL_N:
            self.reeled = min(REEL_M, self.reeled + WINCH_M_S * H_S)
            plant.set({f"winch[{k}].reeled": self.reeled for k in (1, 2, 3, 4)})


def link_run(scene: str, burn_s: float):
    closing = Closing() if scene == "deorbit_net" else None
    rows, wall = dc.run(
        burn_s, 0.0, H_S, True, start_s=START_S, plant_params={"scene": str(SCENES / f"{scene}.toml")}, host=closing, record=RECORD
    )
    return rows, wall, closing


def rms_rate(rows, a, b):
    sel = [r for r in rows if a < r["time"] <= b]
    return math.sqrt(sum(sum(r[f"target.omega_body[{k}]"] ** 2 for k in (1, 2, 3)) for r in sel) / len(sel))


def summary(rows, burn_s):
    """h across the tow line at ignition and its mean over the last 60 s of the burn, and the rms rates of the first and last 60 s."""
    end = START_S + burn_s
    h = lambda a, b: [r["target.h_tow_cross"] for r in rows if a < r["time"] <= b]
    return {
        "h_cross_start": sum(h(START_S - 5, START_S)) / len(h(START_S - 5, START_S)),
        "h_cross_end": sum(h(end - 60, end)) / len(h(end - 60, end)),
        "h_cross_max_burn": max(h(START_S, end)),
        "rate_first_60s": rms_rate(rows, START_S, START_S + 60),
        "rate_last_60s": rms_rate(rows, end - 60, end),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--burn", type=float, default=300.0)
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()
    runs = {}
    for scene in ("deorbit_tumbling", "deorbit_net"):
        rows, wall, closing = link_run(scene, args.burn)
        runs[scene] = rows
        s = summary(rows, args.burn)
        extra = f", impact at {closing.t_impact:.1f} s, ring reeled {closing.reeled:.1f} m" if closing else ""
        print(f"{scene}: {rows[-1]['time']:.0f} s in {wall['total']:.1f} s wall{extra}")
        print(f"  h across the tow line: {s['h_cross_start']:.1f} N m s at ignition, max {s['h_cross_max_burn']:.1f} in the burn, mean {s['h_cross_end']:.1f} over its last 60 s")
        print(f"  rms target rate: {math.degrees(s['rate_first_60s']):.2f} deg/s in the first 60 s of the burn, {math.degrees(s['rate_last_60s']):.2f} in the last 60 s")
        if closing:
            print(f"  contacts in the last 60 s of the burn: min {min(r['contact.count'] for r in rows if r['time'] > rows[-1]['time'] - 60)}")
    if not args.no_plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for scene, rows in runs.items():
            t = [r["time"] for r in rows]
            ax[0].plot(t, [r["target.h_tow_cross"] for r in rows], lw=0.7, label=scene.replace("deorbit_tumbling", "fixed point").replace("deorbit_net", "net"))
            ax[1].plot(t, [math.degrees(math.sqrt(sum(r[f"target.omega_body[{k}]"] ** 2 for k in (1, 2, 3)))) for r in rows], lw=0.7)
        ax[0].set_ylabel("target |h| across the tow line [N m s]")
        ax[1].set_ylabel("target |omega| [deg/s]")
        ax[1].set_xlabel("time [s] (burn from 60 s)")
        ax[0].legend()
        fig.tight_layout()
        out = ROOT / "out"
        out.mkdir(exist_ok=True)
        fig.savefig(out / "deorbit_link.png", dpi=110)
        print(f"wrote {out / 'deorbit_link.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
