#!/usr/bin/env python3
"""A host-side PD controller closes the loop through the FMU, step by step
(fmpy FMU2Slave): on the `tug` scene the chaser's RCS holds the distance to
the target at a set point with a slack tether.

Each step the host reads `rel.distance` and `rel.v_lvlh` (target relative to
the chaser; free space: scene axes), computes
    F = sat(Kp (d - d_ref) + Kd d_dot)   along u = r_rel / |r_rel|
(a positive F pulls the chaser toward the target), rotates it into chaser
body axes with `chaser.q` (ECI -> body, scalar last) and writes
`rcs.force[1..3]`. Gains from the chaser mass alone (the tether is slack at
the set point): Kp = m w^2, Kd = 2 zeta w m, w = 0.3 rad/s, zeta = 1.
Ends in assertions that the distance settles within 1 cm of the set point.
"""

import os
import pathlib
import shutil
import tempfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = os.environ.get("TETHERNET_FMU", str(ROOT / "target" / "fmu" / "tethernet.fmu"))

M_CHASER_KG = 1300.0  # tug.toml
W_RAD_S = 0.3
ZETA = 1.0
KP_N_M = M_CHASER_KG * W_RAD_S**2
KD_N_S_M = 2.0 * ZETA * W_RAD_S * M_CHASER_KG
F_MAX_N = 25.0  # per axis, the paper's RCS (Table 2)
D_REF_M = 101.0  # 0.5 m closer than the straight 100 m tether: slack
H_S = 0.05
T_END_S = 120.0
TOL_M = 0.01


def rotate_eci_to_body(q_xyzw, v):
    """v_B = q v q* for a unit quaternion [x, y, z, w]."""
    x, y, z, w = q_xyzw
    u = np.array([x, y, z])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


def main():
    md = read_model_description(FMU)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = tempfile.mkdtemp()
    extract(FMU, unzip)
    fmu = FMU2Slave(
        guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="loop"
    )
    fmu.instantiate()
    fmu.setString([vr["scene"]], ["tug"])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    rel_r = [vr[f"rel.r_lvlh[{i}]"] for i in (1, 2, 3)]
    rel_v = [vr[f"rel.v_lvlh[{i}]"] for i in (1, 2, 3)]
    q = [vr[f"chaser.q.{c}"] for c in "xyzw"]
    rcs = [vr[f"rcs.force[{i}]"] for i in (1, 2, 3)]
    d_log = []
    n = int(round(T_END_S / H_S))
    for k in range(n):
        (d,) = fmu.getReal([vr["rel.distance"]])
        r = np.array(fmu.getReal(rel_r))
        v = np.array(fmu.getReal(rel_v))
        u = r / np.linalg.norm(r)
        d_dot = float(v @ u)
        f = KP_N_M * (d - D_REF_M) + KD_N_S_M * d_dot
        f_eci = u * f
        f_body = np.clip(rotate_eci_to_body(fmu.getReal(q), f_eci), -F_MAX_N, F_MAX_N)
        fmu.setReal(rcs, list(f_body))
        fmu.doStep(currentCommunicationPoint=k * H_S, communicationStepSize=H_S)
        d_log.append(d)
    (d_end,) = fmu.getReal([vr["rel.distance"]])
    (tension,) = fmu.getReal([vr["tether.tension"]])
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(unzip, ignore_errors=True)
    d_log = np.array(d_log + [d_end])
    tail = d_log[-int(20.0 / H_S) :]
    print(
        f"closed loop: d(0) = {d_log[0]:.4f} m, d({T_END_S:g} s) = {d_end:.4f} m, set point {D_REF_M} m, "
        f"last 20 s within [{tail.min():.4f}, {tail.max():.4f}] m, tension {tension:.3f} N"
    )
    assert abs(d_end - D_REF_M) < TOL_M, f"distance {d_end} m did not settle at {D_REF_M} m"
    assert np.max(np.abs(tail - D_REF_M)) < TOL_M, "distance not held over the last 20 s"
    assert d_log.min() > D_REF_M - 0.2, "overshoot beyond 0.2 m"


if __name__ == "__main__":
    main()
