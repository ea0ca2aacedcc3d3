"""The plant and the GNC controller coupled by name through the plain
fmpy master of examples/deorbit_cosim.py, on a shortened de-orbit (a 60 s
burn): the controller ignites once pointed, holds the thrust axis on the
anti-velocity, the tether stays taut through the burn after its first
bounce, the books close with the thrust's work, and after the burn the
range hold keeps the bodies apart where without it they close in."""

import sys

import numpy as np
import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples"))
import deorbit_cosim  # noqa: E402

START_S, BURN_S = 60.0, 60.0


@pytest.fixture(scope="module")
def with_recovery():
    rows, wall = deorbit_cosim.run(BURN_S, 600.0, 0.1, recovery=True, start_s=START_S)
    print(f"co-simulation of {START_S + BURN_S + 600.0} s: wall {wall}")
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


def test_the_burn_fires_on_time_pointed_at_the_anti_velocity_with_a_taut_tether(with_recovery):
    d = with_recovery
    t, mode = d["time"], d["gnc.mode"]
    burn = mode == 2
    assert np.all(np.isfinite(np.column_stack(list(d.values()))))
    ignition = t[burn][0]
    assert START_S <= ignition <= START_S + 1.0, ignition
    assert abs(t[burn][-1] - (ignition + BURN_S)) < 0.2
    assert np.all(d["thrust"][burn] == 800.0) and np.all(d["thrust"][~burn] == 0.0)
    settled = burn & (t > ignition + 10.0)
    err_deg = np.degrees(d["gnc.pointing_error"][settled])
    print(f"pointing error in the burn after 10 s: max {err_deg.max():.3f} deg; thrust loss max {d['gnc.thrust_loss'][burn].max():.4f} N")
    assert err_deg.max() < 2.0
    # the paper: losses below 7 N in the burn
    assert d["gnc.thrust_loss"][burn].max() < 7.0
    tension = d["tether.tension"][settled]
    print(f"tension in the burn after 10 s: {tension.min():.1f} .. {tension.max():.1f} N")
    assert tension.min() > 0.0
    # the two-body share of 800 N, 5000 / 6300 of it, on average
    assert abs(tension.mean() / (800.0 * 5000.0 / 6300.0) - 1.0) < 0.1


def test_the_plant_books_the_thrust_s_work(with_recovery):
    d = with_recovery
    balance = (
        d["energy.kinetic"] + d["energy.elastic"] + d["energy.potential"] + d["energy.dissipated"]
        - d["energy.external_work"] - d["energy.environment_work"]
    )
    drift = np.abs(balance - balance[0]).max()
    work = np.abs(d["energy.external_work"]).max()
    print(f"ledger drift {drift:.3e} J against {work:.3e} J of external work")
    assert work > 1e7
    assert drift < 1e-6 * work


def test_recovery_keeps_the_bodies_apart_and_without_it_they_close_in(with_recovery):
    after = with_recovery["time"] > START_S + BURN_S + 1.0
    held = with_recovery["rel.distance"][after].min()
    rows, _ = deorbit_cosim.run(BURN_S, 600.0, 0.1, recovery=False, start_s=START_S)
    t = np.array([r["time"] for r in rows])
    free = np.array([r["rel.distance"] for r in rows])[t > START_S + BURN_S + 1.0].min()
    print(f"closest centres of mass after the burn: {held:.2f} m with recovery, {free:.2f} m without")
    assert held > 90.0
    # the tether's rebound sends them at each other at ~0.13 m/s: more
    # than two thirds of the range gone in 600 s (measured: 26.6 m left)
    assert free < 30.0


def test_libcosim_runs_the_same_system_from_its_osp_structure_and_agrees(tmp_path):
    pytest.importorskip("libcosimpy.CosimExecution")
    committed = (ROOT / "examples" / "deorbit" / "OspSystemStructure.xml").read_text()
    assert committed == deorbit_cosim.osp_structure(1300.0, 0.1, True), (
        "examples/deorbit/OspSystemStructure.xml is stale: run `python examples/deorbit_cosim.py --write-osp`"
    )
    # a short burn through both masters: libcosim's fixed-step algorithm is
    # the Jacobi step of the fmpy master; its times are integer nanoseconds
    osp = tmp_path / "OspSystemStructure.xml"
    osp.write_text(deorbit_cosim.osp_structure(20.0, 0.1, True, start_s=5.0, fmu_dir=str(deorbit_cosim.PLANT.parent)))
    cosim = deorbit_cosim.run_libcosim(osp, 40.0, 0.1, every=10)
    fmpy_rows, _ = deorbit_cosim.run(20.0, 15.0, 0.1, True, start_s=5.0)
    by_time = {round(r["time"], 6): r for r in fmpy_rows}
    # each variable against the largest value it takes
    scale = {k: max(max(abs(r[k]) for r in fmpy_rows), 1.0) for k in cosim[0]}
    worst = 0.0
    for row in cosim:
        ref = by_time[round(row["time"], 6)]
        for k, x in row.items():
            worst = max(worst, abs(x - ref[k]) / scale[k])
    print(f"libcosim against the fmpy master over 40 s: largest difference {worst:.2e} of a variable's range")
    assert len(cosim) == 40 and max(r["thrust"] for r in cosim) == 800.0
    assert worst < 1e-9


def test_panel_steering_rolls_the_panel_as_near_the_sun_as_the_thrust_axis_allows():
    # the best a roll about the thrust axis can do: |90 deg - angle(Sun, thrust
    # direction)|; steering reaches it within a minute (from ~90 deg) and
    # leaves the thrust axis where it was
    def incidence(steer):
        rows, _ = deorbit_cosim.run(40.0, 0.0, 0.1, True, start_s=60.0, gnc_params={"panel.steering": steer})
        late = [r for r in rows if r["time"] > 70.0]
        inc = np.degrees([r["gnc.sun_incidence"] for r in late])
        best = []
        for r in late:
            sun = np.array([r[f"sun.direction_eci[{k}]"] for k in (1, 2, 3)])
            v = np.array([r[f"chaser.v_eci[{k}]"] for k in (1, 2, 3)])
            best.append(abs(90.0 - np.degrees(np.arccos(np.dot(sun, -v) / np.linalg.norm(v)))))
        pointing = np.degrees([r["gnc.pointing_error"] for r in late]).max()
        return inc, np.array(best), pointing

    steered, best, pointing_steered = incidence(True)
    free, _, pointing_free = incidence(False)
    print(f"panel off the Sun after 70 s: steered {steered.max():.3f} deg (best {best.min():.3f}), free {free.min():.1f} deg")
    assert np.all(steered - best < 0.05), (steered - best).max()
    assert np.all(free > best + 45.0)
    assert pointing_steered < 0.2 and pointing_free < 0.2
