#!/usr/bin/env python3
"""The paper's IOD capture (section 3.1, Table 1) through the FMU, step by
step with fmpy's FMU2Slave, then the simplified comparison `iod_fixed_point`.

Host sequence (the scene has no timeline), one communication step of h_s =
0.05 s (campaign_lib/law.py, the paper's settings in CaptureLaw): the net is
shot at t = 0; when `contact.impact` latches, wait close_delay_s = 0.8 s,
then reel `winch[1..4].reeled` at winch_m_s = 0.4 m/s while
`net.closing_tension_max` is below stall_n = 2 N (event-driven closing,
paper 4.2; the winches ramp through each step), and once every winch has
reeled reel_m = 1.6 m set `thrust` = 15 N for TOW_S (Table 1: 400 s). The
same law as tests/iod_capture.rs; examples/campaign.py runs it too. When
the tow begins the host switches the `iod` run to the implicit integrator
at 3 ms steps (`solver.method` = 5, `solver.step` = 3e-3, tunable between
steps; tests/iod_capture.rs holds the result to the same assertions that
way): the capture needs verlet's 20 us substeps, the tow does not.
`--verlet-tow` keeps verlet throughout (about 8x the wall time).

Plots like the paper's Figs. 8-10 go to out/: max tensions, contact force and
torque, target angular momentum (total, along and across the tow line) and
body rates, and the comparison with `iod_fixed_point`. The `iod` run writes
its ParaView series to out/iod_series/ (a frame per 0.1 s), and
examples/animate.py draws out/iod_capture.gif from it (out/iod_capture.mp4
too where ffmpeg exists) and a still, out/iod_capture_still.png. Usage:
python examples/iod_capture.py [TOW_S] [--verlet-tow] (default 400). Ends with assertions:
all finite, impact latched, the ring closed, friction damps the angular
momentum across the tow line in the net capture (last 20 s below 10% of its
peak after capture), tail wagging in the fixed-point case (rates do not
decay).
"""

import os
import pathlib
import shutil
import sys
import tempfile
import time
from dataclasses import replace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

import animate  # noqa: E402
from campaign_lib.law import IMPLICIT_TOW, CaptureHost, CaptureLaw  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = os.environ.get("TETHERNET_FMU", str(ROOT / "target" / "fmu" / "tethernet.fmu"))
OUT = ROOT / "out"
LAW = CaptureLaw()  # the paper's settings (campaign_lib/law.py, shared with examples/campaign.py)
H_S = LAW.h_s
REEL_M = LAW.reel_m
SERIES_DIR = OUT / "iod_series"  # the iod run's ParaView time series (output.vtk_dir)
VTK_INTERVAL_S = 0.1  # a frame per 0.1 s: 4074 frames, 182 MB, with the 400 s tow
ANIM_DENSE_S = 5.0  # the animation shows every 0.1 s frame until this long into the tow,
ANIM_SPARSE_S = 4.0  # then one per ANIM_SPARSE_S
SERIES = ["tether.tension_max", "net.tension_max"]
SERIES += [f"contact.force[{i}]" for i in (1, 2, 3)] + [f"contact.torque[{i}]" for i in (1, 2, 3)]
SERIES += [f"target.h_body[{i}]" for i in (1, 2, 3)] + [f"target.omega_body[{i}]" for i in (1, 2, 3)]
SERIES += ["target.h_tow_axial", "target.h_tow_cross"]


def run(scene, tow_s, unzip, md, strings=None, reals=None, tow_solver=None):
    """One run under the law with a tow of `tow_s`; `tow_solver` (e.g.
    IMPLICIT_TOW) switches the integrator when the tow begins."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=scene)
    fmu.instantiate()
    fmu.setString([vr["scene"]], [scene])
    for name, value in (strings or {}).items():
        fmu.setString([vr[name]], [value])
    for name, value in (reals or {}).items():
        fmu.setReal([vr[name]], [value])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    host = CaptureHost(fmu, vr, replace(LAW, tow_s=tow_s, **(tow_solver or {})), winches=scene == "iod", name=scene)
    reals = [vr[n] for n in SERIES]
    log = []
    t = 0.0
    while host.command(t):
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H_S)
        t += H_S
        log.append([t] + list(fmu.getReal(reals)) + list(fmu.getInteger([vr["contact.count"]])))
    fmu.terminate()
    fmu.freeInstance()
    a = np.array(log)
    cols = {n: a[:, i + 1] for i, n in enumerate(SERIES + ["contact.count"])}
    return {"time": a[:, 0], **cols}, host.t_impact, host.t_tow, host.reeled


def animate_capture(t_imp, t_tow):
    """The animation of the `iod` run's ParaView series (examples/animate.py):
    a frame per 0.1 s through the shot, the capture, the closing and the
    first ANIM_DENSE_S s of the tow, then one per ANIM_SPARSE_S s; a GIF, an
    MP4 too where ffmpeg exists, and a still just after the ring closed."""
    t0 = time.time()
    until = (t_tow if t_tow is not None else 10.0) + ANIM_DENSE_S
    frames = animate.load_series(SERIES_DIR, dense_until=until, dense_dt=0.1, sparse_dt=ANIM_SPARSE_S)
    t_close = t_imp + LAW.close_delay_s if t_imp is not None else None
    events = {"impact": t_imp, "close": t_close, "tow": t_tow, "thrust_n": LAW.thrust_n}
    still = ((t_tow if t_tow is not None else frames[-1].t) + 0.5, OUT / "iod_capture_still.png")
    outs = [animate.render(frames, OUT / "iod_capture.gif", fps=10, events=events, still=still)]
    if shutil.which("ffmpeg"):
        outs.append(animate.render(frames, OUT / "iod_capture.mp4", fps=10, events=events))
    size = sum(f.stat().st_size for f in SERIES_DIR.iterdir()) / 1e6
    print(f"series in {SERIES_DIR} ({len(animate.collection(SERIES_DIR))} frames, {size:.0f} MB)")
    print(f"animation ({len(frames)} frames, t = {frames[0].t:.1f}..{frames[-1].t:.1f} s, {time.time() - t0:.0f} s wall): " + " ".join(str(o) for o in outs) + f" {still[1]}")


def hnorm(r):
    return np.sqrt(sum(r[f"target.h_body[{i}]"] ** 2 for i in (1, 2, 3)))


def main():
    args = [a for a in sys.argv[1:] if a != "--verlet-tow"]
    tow_s = float(args[0]) if args else 400.0
    tow_solver = None if "--verlet-tow" in sys.argv else IMPLICIT_TOW
    md = read_model_description(FMU)
    unzip = tempfile.mkdtemp()
    extract(FMU, unzip)
    OUT.mkdir(exist_ok=True)
    try:
        t0 = time.time()
        if SERIES_DIR.exists():
            shutil.rmtree(SERIES_DIR)
        vtk = {"strings": {"output.vtk_dir": str(SERIES_DIR)}, "reals": {"output.vtk_interval": VTK_INTERVAL_S}}
        iod, t_imp, t_tow, reeled = run("iod", tow_s, unzip, md, tow_solver=tow_solver, **vtk)
        wall_iod = time.time() - t0
        t0 = time.time()
        fix, _, f_tow, _ = run("iod_fixed_point", tow_s, unzip, md)
        wall_fix = time.time() - t0
    finally:
        shutil.rmtree(unzip, ignore_errors=True)

    for r in (iod, fix):
        for n, v in r.items():
            assert np.all(np.isfinite(v)), f"{n} is not finite"
    t = iod["time"]

    def fig(name, panels):
        f, axs = plt.subplots(len(panels), 1, figsize=(9, 3 * len(panels)), sharex=True)
        for ax, (ylabel, series, tt) in zip(np.atleast_1d(axs), panels):
            for label, y in series:
                ax.plot(tt, y, label=label)
            ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
            ax.legend()
        np.atleast_1d(axs)[-1].set_xlabel("time [s]")
        f.tight_layout()
        f.savefig(OUT / name, dpi=100)
        plt.close(f)

    fig("iod_tensions.png", [("max tension [N]", [("tether", iod["tether.tension_max"]), ("net", iod["net.tension_max"])], t)])
    fig(
        "iod_contact.png",
        [
            ("contact force [N] (chaser LVLH)", [(f"F_{a}", iod[f"contact.force[{i}]"]) for i, a in zip((1, 2, 3), "xyz")], t),
            ("contact torque [N m] (target body)", [(f"M_{a}", iod[f"contact.torque[{i}]"]) for i, a in zip((1, 2, 3), "xyz")], t),
        ],
    )
    deg = 180.0 / np.pi
    fig(
        "iod_target_motion.png",
        [
            (
                "I w [N m s]",
                [("|I w|", hnorm(iod)), ("along the tow line", iod["target.h_tow_axial"]), ("across it", iod["target.h_tow_cross"])],
                t,
            ),
            ("body rate [deg/s]", [(f"w_{a}", iod[f"target.omega_body[{i}]"] * deg) for i, a in zip((1, 2, 3), "xyz")], t),
        ],
    )
    fig(
        "iod_vs_fixed_point.png",
        [
            ("|I w| net capture [N m s]", [("net capture", hnorm(iod))], t),
            ("|I w| fixed point [N m s]", [("fixed point", hnorm(fix))], fix["time"]),
            ("fixed point body rate [deg/s]", [(f"w_{a}", fix[f"target.omega_body[{i}]"] * deg) for i, a in zip((1, 2, 3), "xyz")], fix["time"]),
        ],
    )

    h_iod, h_fix = hnorm(iod), hnorm(fix)
    towing = t > t_tow
    early = towing & (t <= t_tow + 60.0)
    tail = t > t[-1] - 20.0
    cross = iod["target.h_tow_cross"]
    cross_ratio = cross[tail].mean() / cross[early].max()
    h_ratio = h_iod[tail].mean() / h_iod[early].max()
    ratio_fix = h_fix[fix["time"] > fix["time"][-1] - 20.0].mean() / h_fix[0]
    print(
        f"iod: impact {t_imp:.2f} s, tow {t_tow:.2f}..{t[-1]:.2f} s "
        f"({'implicit at %g s steps' % tow_solver['tow_step_s'] if tow_solver else 'verlet'}), wall {wall_iod:.0f} s; "
        f"|h| last 20 s / peak after capture = {h_ratio:.3f}; across the tow line {cross_ratio:.4f}; "
        f"along it {iod['target.h_tow_axial'][towing][0]:+.3f} -> {iod['target.h_tow_axial'][tail].mean():+.3f} N m s"
    )
    print(f"iod_fixed_point: tow from {f_tow:.2f} s, wall {wall_fix:.0f} s; |h| end / initial = {ratio_fix:.3f}")
    print(f"plots in {OUT}: iod_tensions.png iod_contact.png iod_target_motion.png iod_vs_fixed_point.png")
    animate_capture(t_imp, t_tow)

    assert t_imp is not None, "the net hit the target"
    assert reeled >= REEL_M, f"the ring closed ({reeled} m reeled)"
    if tow_s >= 100.0:
        assert (iod["contact.count"][towing] > 0).mean() > 0.95, "the net holds the target"
        assert cross_ratio < 0.1, f"friction damps the tumble across the tow line: {cross_ratio}"
    w = np.sqrt(sum(fix[f"target.omega_body[{i}]"] ** 2 for i in (1, 2, 3)))
    ft = fix["time"] - f_tow
    span = min(30.0, tow_s / 3)
    first, last = w[(ft > 0) & (ft <= span)], w[ft > tow_s - span]
    assert np.sqrt(np.mean(last**2)) > 0.5 * np.sqrt(np.mean(first**2)), "fixed point: rates decayed, no tail wagging"


if __name__ == "__main__":
    main()
