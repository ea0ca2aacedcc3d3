#!/usr/bin/env python3
"""The paper's section 4.1 end to end through libcosim: the 1300 s burn of
the `deorbit` preset under the tethernet_gnc controller, then the coast to
the 120 km atmospheric interface; the same burn without post-burn recovery;
the figures the paper gives, printed and written to out/deorbit_figures.json,
and the plots of its Figs. 13-14 (and altitude, flight path angle, attitude
error, RCS duty) in out/.

  python examples/deorbit_figures.py [--interface-km 120] [--h 0.1] [--no-plots]

Definitions (the paper's words, made precise):
- delta-v: the thrust's acceleration of the whole stack integrated over the
  burn, sum(T h / (m_chaser + m_target)); the rocket equation on the stack
  mass is printed beside it.
- thrust losses: the along-track force the burn does not deliver because
  the stack is not aligned with the anti-velocity: the chaser's thrust
  T (1 - cos theta), theta its thrust axis off the anti-velocity (the
  controller's gnc.thrust_loss), plus the tether's S (1 - cos phi), phi the
  chaser-to-target line off the velocity (S the tension).
- flight path angle: inertial, of the chaser, interpolated where its WGS-84
  altitude crosses the interface.
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import deorbit_cosim as dc  # noqa: E402

ROOT = dc.ROOT
MU = 3.986004418e14  # m^3/s^2 (the plant's)
R_EQ = 6378137.0  # m, WGS-84 equatorial radius
M_TARGET = 5000.0  # kg, Table 2 (the preset)
START_S, BURN_S = 60.0, 1300.0  # the controller's defaults


def crossing(rows, key, level):
    """Time and row fraction where `key` first falls through `level` after the burn (linear)."""
    for a, b in zip(rows, rows[1:]):
        if a["time"] > START_S + BURN_S and a[key] >= level > b[key]:
            w = (a[key] - level) / (a[key] - b[key])
            return a, b, w
    return None


def tether_loss(r):
    """S (1 - cos phi): the tension's share off the velocity direction,
    (-sin g, cos g, 0) in the paper's LVLH (X toward the Earth, Y along-track)."""
    g = r["chaser.flight_path_angle"]
    rel = [r["rel.r_lvlh[1]"], r["rel.r_lvlh[2]"], r["rel.r_lvlh[3]"]]
    n = math.sqrt(sum(x * x for x in rel))
    cos_phi = (-rel[0] * math.sin(g) + rel[1] * math.cos(g)) / n
    return r["tether.tension"] * (1.0 - cos_phi)


def impulsive_fpa(dv, h0=600e3, h_if=120e3):
    """Flight path angle at the interface after an impulsive retro burn of `dv` on the circular orbit at h0 (spherical Earth)."""
    r0, r1 = R_EQ + h0, R_EQ + h_if
    v0 = math.sqrt(MU / r0) - dv
    v1 = math.sqrt(v0 * v0 + 2.0 * MU * (1.0 / r1 - 1.0 / r0))
    return -math.degrees(math.acos(min(1.0, r0 * v0 / (r1 * v1))))


def equivalent_impulse(fpa_deg, h_if=120e3):
    """The impulsive retro burn that reaches the interface at `fpa_deg` (bisection)."""
    lo, hi = 0.0, 1000.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if impulsive_fpa(mid, h_if=h_if) > fpa_deg else (lo, mid)
    return 0.5 * (lo + hi)


def figures(rows, quiet, interface_m):
    """The section 4.1 numbers from the recovery run `rows` and the no-recovery run `quiet`."""
    h = rows[1]["time"] - rows[0]["time"]
    burn = [r for r in rows if START_S < r["time"] <= START_S + BURN_S]
    settled = [r for r in burn if r["time"] > START_S + 100.0]
    equilibrium = [r for r in burn if r["time"] > START_S + BURN_S - 300.0]
    dv = sum(r["thrust"] * h / (r["chaser.mass"] + M_TARGET) for r in burn)
    m0, m1 = burn[0]["chaser.mass"] + M_TARGET, burn[-1]["chaser.mass"] + M_TARGET
    used = burn[-1]["chaser.propellant_used"] - burn[0]["chaser.propellant_used"]
    isp_g0 = BURN_S * 800.0 / used
    loss = [r["gnc.thrust_loss"] + tether_loss(r) for r in settled]
    cross = crossing(rows, "chaser.altitude", interface_m)
    fpa = None
    if cross:
        a, b, w = cross
        fpa = math.degrees(a["chaser.flight_path_angle"] + w * (b["chaser.flight_path_angle"] - a["chaser.flight_path_angle"]))
    post = lambda rs: [r for r in rs if START_S + BURN_S < r["time"] <= START_S + BURN_S + 900.0]
    return {
        "delta_v_m_s": dv,
        "delta_v_rocket_equation_m_s": isp_g0 * math.log(m0 / m1),
        "propellant_burn_kg": used,
        "fpa_at_interface_deg": fpa,
        "fpa_impulsive_deg": impulsive_fpa(dv, h_if=interface_m),
        "delta_v_equivalent_impulse_m_s": equivalent_impulse(fpa, interface_m) if fpa is not None else None,
        "interface_time_s": (a["time"] + w * (b["time"] - a["time"])) if cross else None,
        "thrust_loss_max_n": max(loss),
        "thrust_loss_max_with_transient_n": max(r["gnc.thrust_loss"] + tether_loss(r) for r in burn),
        "thrust_loss_equilibrium_n": max(r["gnc.thrust_loss"] + tether_loss(r) for r in equilibrium),
        "pointing_error_max_deg": math.degrees(max(r["gnc.pointing_error"] for r in settled)),
        "tension_min_burn_n": min(r["tether.tension"] for r in settled),
        "tension_mean_burn_n": sum(r["tether.tension"] for r in settled) / len(settled),
        # two masses on a line: the tether carries T m_target / (m_chaser + m_target)
        "tension_two_mass_n": sum(r["thrust"] * M_TARGET / (r["chaser.mass"] + M_TARGET) for r in settled) / len(settled),
        "tension_max_n": max(r["tether.tension"] for r in burn),
        "body_distance_min_recovery_m": min(r["contact.body_distance"] for r in post(rows)),
        "body_distance_min_no_recovery_m": min(r["contact.body_distance"] for r in post(quiet)),
        "body_force_max_no_recovery_n": max(r["contact.body_force"] for r in post(quiet)),
        "rcs_duty_post_burn": post(rows)[-1]["gnc.rcs_duty"],
    }


def plots(rows, quiet, out: pathlib.Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = [r["time"] for r in rows]
    tq = [r["time"] for r in quiet]
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    rcs = [math.sqrt(sum(r[f"rcs.force[{k}]"] ** 2 for k in (1, 2, 3))) for r in rows]
    ax[0, 0].plot(t, rcs, lw=0.6)
    ax[0, 0].set_ylabel("RCS force norm [N]")
    ax[0, 0].set_title("(13a) chaser control force")
    ax[0, 1].plot(t, [r["gnc.thrust_loss"] + tether_loss(r) for r in rows], lw=0.6)
    ax[0, 1].set_ylabel("thrust losses [N]")
    ax[0, 1].set_yscale("symlog", linthresh=0.1)
    ax[0, 1].set_title("(13b) thrust losses: T(1-cos theta) + S(1-cos phi)")
    ax[1, 0].plot(t, [r["tether.tension"] for r in rows], lw=0.6)
    ax[1, 0].set_ylabel("tether tension [N]")
    ax[1, 0].set_title("(14a) tension")
    ax[1, 1].plot(t, [r["contact.body_distance"] for r in rows], lw=0.8, label="recovery on")
    ax[1, 1].plot(tq, [r["contact.body_distance"] for r in quiet], lw=0.8, label="recovery off")
    ax[1, 1].set_ylabel("closest body distance [m]")
    ax[1, 1].set_title("(14b) chaser-target distance")
    ax[1, 1].legend()
    for a in ax[1]:
        a.set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out / "deorbit_fig13_14.png", dpi=110)
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    ax[0, 0].plot(t, [r["chaser.altitude"] / 1e3 for r in rows])
    ax[0, 0].set_ylabel("altitude (WGS-84) [km]")
    ax[0, 1].plot(t, [math.degrees(r["chaser.flight_path_angle"]) for r in rows])
    ax[0, 1].set_ylabel("flight path angle [deg]")
    ax[1, 0].plot(t, [math.degrees(r["gnc.pointing_error"]) for r in rows], lw=0.6)
    ax[1, 0].set_yscale("log")
    ax[1, 0].set_ylabel("attitude error [deg]")
    ax[1, 1].plot(t, [r["gnc.rcs_duty"] for r in rows])
    ax[1, 1].set_ylabel("RCS duty cycle (cumulative)")
    for a in ax[1]:
        a.set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out / "deorbit_trajectory.png", dpi=110)


def mission(h, interface_m, coast_s=3000.0, segments=0):
    """Through libcosim: the burn with recovery to the interface, and the
    burn without recovery for 900 s after it; (rows, quiet rows, wall s of the first)."""
    with tempfile.TemporaryDirectory() as tmp:
        osp = {}
        for recovery in (True, False):
            osp[recovery] = pathlib.Path(tmp) / f"recovery_{recovery}" / "OspSystemStructure.xml"
            osp[recovery].parent.mkdir()
            osp[recovery].write_text(dc.osp_structure(BURN_S, h, recovery, fmu_dir=str(dc.PLANT.parent), segments=segments))
        t0 = time.perf_counter()
        rows = dc.run_libcosim(osp[True], START_S + BURN_S + coast_s, h, every=10, until_altitude_m=interface_m)
        wall = time.perf_counter() - t0
        quiet = dc.run_libcosim(osp[False], START_S + BURN_S + 900.0, h, every=10)
    return rows, quiet, wall


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--interface-km", type=float, default=120.0)
    ap.add_argument("--h", type=float, default=0.1, help="communication step [s]")
    ap.add_argument("--coast", type=float, default=3000.0, help="longest coast after the burn [s]")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out")
    args = ap.parse_args()
    interface_m = args.interface_km * 1e3
    args.out.mkdir(parents=True, exist_ok=True)
    rows, quiet, wall = mission(args.h, interface_m, args.coast)
    _, split = dc.run(0.0, 0.0, args.h, True, start_s=200.0)
    fig = figures(rows, quiet, interface_m)
    fig["libcosim_wall_s"] = wall
    fig["simulated_s"] = rows[-1]["time"]
    fig["share_fmpy_200s"] = {k: split[k] / split["total"] for k in ("plant", "controller", "master")}
    (args.out / "deorbit_figures.json").write_text(json.dumps(fig, indent=2) + "\n")
    print(f"libcosim: {fig['simulated_s']:.0f} s simulated (burn {BURN_S:.0f} s, coast to {args.interface_km:.0f} km) in {wall:.1f} s wall, h = {args.h} s")
    sh = fig["share_fmpy_200s"]
    print(f"  share of the wall in the fmpy master over 200 s: plant {sh['plant']:.0%}, controller {sh['controller']:.0%}, master {sh['master']:.0%}")
    print(f"delta-v {fig['delta_v_m_s']:.1f} m/s (rocket equation {fig['delta_v_rocket_equation_m_s']:.1f}; paper 160), propellant {fig['propellant_burn_kg']:.0f} kg (paper 330)")
    fpa = fig["fpa_at_interface_deg"]
    print(f"flight path angle at {args.interface_km:.0f} km: {fpa:.2f} deg at t = {fig['interface_time_s']:.0f} s (paper -1.6; an impulse of this delta-v gives {fig['fpa_impulsive_deg']:.2f}, of 160 m/s {impulsive_fpa(160.0):.2f})")
    print(f"  the finite burn reaches the interface as an impulse of {fig['delta_v_equivalent_impulse_m_s']:.1f} m/s would: thrusting along a {BURN_S / (2 * math.pi * math.sqrt((R_EQ + 600e3) ** 3 / MU)) * 360:.0f} deg arc lowers the perigee less than the same delta-v at one point")
    print(f"thrust losses: max {fig['thrust_loss_max_with_transient_n']:.3f} N in the burn, {fig['thrust_loss_max_n']:.4f} N after its first 100 s, {fig['thrust_loss_equilibrium_n']:.4f} N in its last 300 s (paper: < 7 N, < 1 N at equilibrium); pointing error after 100 s: max {fig['pointing_error_max_deg']:.3f} deg")
    print(f"tension through the burn after 100 s: min {fig['tension_min_burn_n']:.0f} N, mean {fig['tension_mean_burn_n']:.0f} N (two-mass prediction {fig['tension_two_mass_n']:.0f}), peak {fig['tension_max_n']:.0f} N")
    print(f"closest body distance in the 900 s after the burn: {fig['body_distance_min_recovery_m']:.1f} m with recovery, {fig['body_distance_min_no_recovery_m']:.2f} m without (peak contact force {fig['body_force_max_no_recovery_n']:.0f} N)")
    if not args.no_plots:
        plots(rows, quiet, args.out)
        print(f"wrote {args.out / 'deorbit_fig13_14.png'}, {args.out / 'deorbit_trajectory.png'}, {args.out / 'deorbit_figures.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
