"""fmpy's `simulate_fmu` (Co-Simulation) runs every preset; the `tug` and
`deploy` results match the independent reference of
`reference/make_reference.py` (scipy DOP853 with slack/taut switch location)."""

import time

import numpy as np
import pytest
from conftest import PRESETS, REFERENCE, load_csv
from fmpy import simulate_fmu

# short runs: the point is that every preset initialises and steps cleanly
SHORT_S = {"deploy": 0.2, "tug": 1.0, "iod": 0.2, "deorbit": 1.0, "envisat": 0.5, "envisat_conical": 0.5}


def load_reference(name):
    return load_csv(REFERENCE / name)


@pytest.mark.parametrize("preset", PRESETS)
def test_every_preset_runs_with_finite_outputs(fmu_path, model_description, preset):
    outputs = [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    started = time.time()
    res = simulate_fmu(
        fmu_path,
        start_values={"scene": preset},
        stop_time=SHORT_S[preset],
        output_interval=SHORT_S[preset] / 10,
        output=outputs,
    )
    wall = time.time() - started
    print(f"{preset}: {SHORT_S[preset]} s simulated in {wall:.2f} s wall")
    assert res["time"][-1] == pytest.approx(SHORT_S[preset])
    for n in outputs:
        assert np.all(np.isfinite(res[n])), f"{preset}: {n} not finite"


# tension tolerance, relative to the quasi-static tension thrust * m_t / m_total = 635 N:
# the reference is converged far below this; the scene's verlet must stay within 1e-4
# (0.064 N; the core's CLI showed 0.003 N max over 20 s when this test was written).
TUG_TOL_REL = 1e-4
TUG_QUASI_STATIC_N = 635.0


def test_tug_tension_matches_reference(fmu_path):
    ref = load_reference("tug_reference.csv")
    res = simulate_fmu(
        fmu_path,
        start_values={"scene": "tug", "thrust": 800.0},
        stop_time=float(ref["t_s"][-1]),
        output_interval=0.01,
        output=["tether.tension", "rel.distance"],
    )
    t = res["time"]
    assert len(t) == len(ref) and np.allclose(t, ref["t_s"], atol=1e-9)
    err = np.abs(res["tether.tension"] - ref["tether_tension_n"])
    worst = int(np.argmax(err))
    print(f"tug: max |dT| = {err.max():.3f} N at t = {t[worst]} s ({err.max() / TUG_QUASI_STATIC_N:.2e} of 635 N)")
    assert err.max() <= TUG_TOL_REL * TUG_QUASI_STATIC_N
    # the distance follows from the same motion: 10 um over 20 s
    assert np.max(np.abs(res["rel.distance"] - ref["rel_distance_m"])) <= 1e-5


# deploy: bullet positions over the first 0.6 s (the motion turns chaotic later).
# The scene's own integrator (verlet, automatic substeps) within 2 mm (0.1 % of the
# 2 m net); rk4 at 5 us within 0.5 mm shows the FMU converges to the reference.
DEPLOY_CASES = {
    "scene integrator": ({}, 2e-3),
    "rk4 5 us": ({"solver.method": 3, "solver.step": 5e-6}, 0.5e-3),
}


@pytest.mark.parametrize("case", DEPLOY_CASES)
def test_deploy_bullets_match_reference(fmu_path, case):
    solver, tol_m = DEPLOY_CASES[case]
    ref = load_reference("deploy_reference.csv")
    names = [f"bullet[{k}].r_lvlh[{i}]" for k in range(1, 5) for i in (1, 2, 3)]
    res = simulate_fmu(
        fmu_path,
        start_values={"scene": "deploy", **solver},
        stop_time=float(ref["t_s"][-1]),
        output_interval=0.01,
        output=names,
    )
    assert len(res) == len(ref)
    worst = 0.0
    for k in range(1, 5):
        for i, a in zip((1, 2, 3), "xyz"):
            got = res[f"bullet[{k}].r_lvlh[{i}]"]
            want = ref[f"bullet{k}_{a}_m"]
            worst = max(worst, float(np.max(np.abs(got - want))))
    print(f"deploy, {case}: max bullet position error {worst * 1e3:.4f} mm")
    assert worst <= tol_m
