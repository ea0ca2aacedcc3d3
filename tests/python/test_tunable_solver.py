"""`solver.method` and `solver.step` are tunable: a host switches the
integrator between communication steps, from the current state (the demo
does it for the IOD tow). The switched run follows the verlet run within the
implicit scheme's error; an FMU state carries the integrator it was taken
with, so a restore replays the switch bit for bit; a bad value is refused
by name and the instance steps on with the integrator it had."""

import numpy as np
import pytest
from test_slave import H, expect_error, run, start

IMPLICIT, VERLET = 5, 2
THRUST = {"thrust": 800.0}  # a tug that pulls: the tether works
PROBES = ["rel.distance", "tether.tension", "chaser.r_eci[1]", "chaser.v_eci[2]", "target.omega_body[1]"]


def test_the_solver_parameters_are_tunable_and_the_physics_fixed(model_description):
    by = {v.name: v for v in model_description.modelVariables}
    assert by["solver.method"].variability == "tunable" and by["solver.step"].variability == "tunable"
    fixed = [v.name for v in model_description.modelVariables if v.causality == "parameter" and v.variability != "tunable"]
    assert "tether.youngs_modulus" in fixed and "scene" in fixed and "solver.rtol" in fixed
    assert all(by[n].variability == "fixed" for n in fixed)


def switched(slave, vr, n_before, n_after, method=IMPLICIT, step=1e-3):
    """tug under verlet for n_before steps, then `method` at `step`."""
    probes = [vr[n] for n in PROBES]
    start(slave, vr, reals=THRUST)
    before = run(slave, probes, 0.0, n_before)
    slave.setReal([vr["solver.step"]], [step])
    slave.setInteger([vr["solver.method"]], [method])
    return before, run(slave, probes, n_before * H, n_after)


def test_a_switch_to_implicit_converges_to_the_verlet_run_at_first_order(new_slave, vr):
    """After the switch at 1 s the trajectory is the first-order scheme's:
    it differs from verlet's by O(h), 10x less at a 10x smaller step."""
    probes = [vr[n] for n in PROBES]
    s, _ = new_slave("verlet")
    start(s, vr, reals=THRUST)
    ref = run(s, probes, 0.0, 300)
    diff = {}
    for step in (1e-3, 1e-4):
        s2, _ = new_slave(f"switched {step}")
        before, after = switched(s2, vr, 100, 200, step=step)
        np.testing.assert_array_equal(before, ref[:100])
        assert np.all(np.isfinite(after))
        diff[step] = np.abs(after[:, :2] - ref[100:, :2]).max(axis=0)  # distance [m], tension [N]
    print(diff)
    assert diff[1e-3][0] < 1e-3 and diff[1e-3][1] < 2e-3 * np.abs(ref[:, 1]).max(), diff
    ratio = diff[1e-3] / diff[1e-4]
    assert np.all((ratio > 5) & (ratio < 20)), f"not first order: ratios {ratio}"


def test_a_restored_state_carries_its_integrator_and_replays_the_switch(new_slave, vr):
    probes = [vr[n] for n in PROBES]
    s, _ = new_slave("a")
    start(s, vr, reals=THRUST)
    run(s, probes, 0.0, 50)
    before_switch = s.getFMUstate()
    s.setReal([vr["solver.step"]], [2e-3])
    s.setInteger([vr["solver.method"]], [IMPLICIT])
    after_switch = s.getFMUstate()
    first = run(s, probes, 50 * H, 60)
    # back to the verlet state: its continuation is verlet's, switching
    # again from there replays the implicit run
    s.setFMUstate(before_switch)
    assert s.getInteger([vr["solver.method"]]) == [1]
    verlet_again = run(s, probes, 50 * H, 60)
    assert not np.array_equal(verlet_again, first)
    s.setFMUstate(before_switch)
    s.setReal([vr["solver.step"]], [2e-3])
    s.setInteger([vr["solver.method"]], [IMPLICIT])
    np.testing.assert_array_equal(run(s, probes, 50 * H, 60), first)
    # and a state taken after the switch, in a fresh instance, brings it
    s2, _ = new_slave("b")
    start(s2, vr, reals=THRUST)
    s2.setFMUstate(s2.deSerializeFMUstate(s.serializeFMUstate(after_switch)))
    assert s2.getInteger([vr["solver.method"]]) == [IMPLICIT]
    assert s2.getReal([vr["solver.step"]]) == [2e-3]
    np.testing.assert_array_equal(run(s2, probes, 50 * H, 60), first)


def test_back_to_the_scenes_integrator_is_verlet_again(new_slave, vr):
    """tug's own integrator is verlet: method 1 and step 0 after implicit
    continue as method 2 with the automatic step would."""
    probes = [vr[n] for n in PROBES]
    s, _ = new_slave("x")
    _, _ = switched(s, vr, 20, 20)
    state = s.getFMUstate()
    s.setReal([vr["solver.step"]], [0.0])
    s.setInteger([vr["solver.method"]], [1])
    own = run(s, probes, 40 * H, 30)
    s.setFMUstate(state)
    s.setReal([vr["solver.step"]], [0.0])
    s.setInteger([vr["solver.method"]], [VERLET])
    np.testing.assert_array_equal(run(s, probes, 40 * H, 30), own)


@pytest.mark.parametrize(
    "name, value, says",
    [("solver.step", 1e-12, "solver.step"), ("solver.step", -1.0, "solver.step"), ("solver.method", 9, "solver.method = 9")],
)
def test_a_bad_value_between_steps_is_refused_and_the_run_goes_on(new_slave, vr, name, value, says):
    probes = [vr[n] for n in PROBES]
    s, log = new_slave("bad")
    ref, _ = new_slave("ref", log=log)  # fmpy's logger proxy keeps the last callbacks
    start(s, vr, reals=THRUST)
    start(ref, vr, reals=THRUST)
    run(s, probes, 0.0, 10)
    run(ref, probes, 0.0, 10)
    setter = s.setInteger if name == "solver.method" else s.setReal
    expect_error(log, lambda: setter([vr[name]], [value]), says)
    assert s.getInteger([vr["solver.method"]]) == [1] and s.getReal([vr["solver.step"]]) == [0.0]
    np.testing.assert_array_equal(run(s, probes, 10 * H, 10), run(ref, probes, 10 * H, 10))


def test_after_terminate_the_solver_is_no_longer_tunable(new_slave, vr):
    s, log = new_slave("t")
    start(s, vr, reals=THRUST)
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    s.terminate()
    expect_error(log, lambda: s.setInteger([vr["solver.method"]], [IMPLICIT]), "fmi2SetInteger", "Terminated")
    # while a fixed parameter is refused between steps already
    s2, log2 = new_slave("f")
    start(s2, vr, reals=THRUST)
    expect_error(log2, lambda: s2.setReal([vr["solver.rtol"]], [1e-8]), "solver.rtol is a fixed parameter")


def test_work_factorizations_counts_the_implicit_schemes_factorizations(new_slave, vr):
    """`work.factorizations` stays 0 under verlet; after the switch each
    communication step factors afresh at its first implicit step, and the
    later steps reuse that factor while the conjugate gradients converge,
    so the count lies between one per communication step and one per
    implicit step (the tug's tether does not snap)."""
    s, _ = new_slave("counted")
    counter = [vr["work.factorizations"]]
    start(s, vr, reals=THRUST)
    run(s, [vr["rel.distance"]], 0.0, 20)
    assert s.getInteger(counter) == [0]
    step = 1e-3
    s.setReal([vr["solver.step"]], [step])
    s.setInteger([vr["solver.method"]], [IMPLICIT])
    n = 30
    run(s, [vr["rel.distance"]], 20 * H, n)
    count = s.getInteger(counter)[0]
    print(count)
    assert n <= count <= n * round(H / step), count
