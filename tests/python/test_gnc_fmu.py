"""The GNC controller FMU on its own: fmpy validates it, it honours the
same contract as the plant (mode table, NaN and out-of-range values,
parameters only before initialization, FMU states bit for bit), and its
outputs change only at its samples (zero-order hold)."""

import math
import pathlib
import shutil

import numpy as np
import pytest
from conftest import ROOT, Log, make_callbacks
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

GNC = ROOT / "target" / "fmu" / "tethernet_gnc.fmu"
PLANT = ROOT / "target" / "fmu" / "tethernet.fmu"


@pytest.fixture(scope="module")
def gnc_md():
    if not GNC.is_file():
        pytest.fail(f"no FMU at {GNC}: run `make fmu`")
    return read_model_description(str(GNC))


@pytest.fixture(scope="module")
def gvr(gnc_md):
    return {v.name: v.valueReference for v in gnc_md.modelVariables}


@pytest.fixture(scope="module")
def gnc_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("gnc")
    extract(str(GNC), str(d))
    yield str(d)
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture
def new_gnc(gnc_dir, gnc_md):
    made = []

    def make(name="gnc"):
        log = Log()
        cb = make_callbacks(log)
        s = FMU2Slave(guid=gnc_md.guid, unzipDirectory=gnc_dir, modelIdentifier="tethernet_gnc", instanceName=name)
        s.instantiate(callbacks=cb, loggingOn=True)
        s._test_callbacks = cb
        made.append(s)
        return s, log

    yield make
    for s in made:
        s.freeInstance()


def level_flight(s, gvr, v=7558.0):
    """Inputs of a chaser in a circular orbit, body axes on ECI, target 103 m ahead."""
    s.setReal([gvr["chaser.r_eci[1]"], gvr["chaser.v_eci[2]"], gvr["rel.r_lvlh[2]"]], [6.978e6, v, 103.0])


def start(s, gvr, reals=None, booleans=None):
    for name, x in (reals or {}).items():
        s.setReal([gvr[name]], [x])
    for name, x in (booleans or {}).items():
        s.setBoolean([gvr[name]], [x])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()


def test_fmpy_validates_the_controller_and_its_names_match_the_plant():
    assert validate_fmu(str(GNC)) == []
    plant = {v.name: v.causality for v in read_model_description(str(PLANT)).modelVariables}
    gnc = read_model_description(str(GNC)).modelVariables
    for v in gnc:
        if v.causality == "output" and not v.name.startswith("gnc."):
            assert plant.get(v.name) == "input", f"{v.name} drives no plant input"
        if v.causality == "input":
            assert plant.get(v.name) == "output", f"{v.name} reads no plant output"


def test_commands_change_only_at_samples_and_hold_between(new_gnc, gvr):
    # period 0.1 s, host steps of 0.02 s: the torque answers an input change
    # at the next sample, not before
    s, _ = new_gnc()
    start(s, gvr, reals={"gnc.period": 0.1})
    level_flight(s, gvr)
    tau = [gvr["control.torque[3]"]]
    seen = []
    for k in range(15):
        if k == 6:  # at t = 0.12 s the chaser starts turning about body z
            s.setReal([gvr["chaser.omega_body[3]"]], [0.01])
        s.doStep(currentCommunicationPoint=k * 0.02, communicationStepSize=0.02)
        seen.append(s.getReal(tau)[0])
    # samples at 0, 0.1, 0.2: the rate read at 0.2 s shows after the step that holds it
    assert seen[:10] == [seen[0]] * 10, seen
    assert seen[10] != seen[9] and seen[10:] == [seen[10]] * 5, seen
    assert seen[10] < seen[9], "damping opposes the rate"


def test_nan_out_of_range_and_late_parameters_are_refused_by_name(new_gnc, gvr):
    s, log = new_gnc()
    with pytest.raises(FMICallException):
        s.setReal([gvr["tether.tension"]], [math.nan])
    assert "tether.tension = NaN: expected a finite value" in log.text()
    s.setReal([gvr["gnc.period"]], [-1.0])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    assert "gnc.period = -1: expected > 0" in log.text()
    s.setReal([gvr["gnc.period"]], [0.01])
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    assert "rcs.min_impulse = 0.5 N.s" in log.text()
    s.setReal([gvr["gnc.period"]], [0.1])
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.setReal([gvr["burn.thrust"]], [100.0])
    assert "burn.thrust is a fixed parameter" in log.text()
    # an unconnected attitude is refused at the step, the instance goes on
    s.setReal([gvr["chaser.q.w"]], [0.0])
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert "expected a unit quaternion" in log.text()
    s.setReal([gvr["chaser.q.w"]], [1.0])
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)


def test_fmu_state_and_serialized_state_continue_bit_identically(new_gnc, gvr, gnc_md):
    outs = [v.valueReference for v in gnc_md.modelVariables if v.causality == "output" and v.type == "Real"]

    def run(s, t0, n):
        rows = []
        for k in range(n):
            t = t0 + k * 0.1
            # a slowly turning, drifting chaser so the commands move
            s.setReal([gvr["chaser.omega_body[3]"], gvr["rel.r_lvlh[2]"]], [0.002 * math.sin(t), 103.0 + 0.5 * math.sin(0.3 * t)])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=0.1)
            rows.append(s.getReal(outs))
        return np.array(rows)

    s, _ = new_gnc("s")
    start(s, gvr, reals={"burn.start": 1.0, "burn.duration": 2.0})
    level_flight(s, gvr)
    run(s, 0.0, 20)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    first = run(s, 2.0, 30)
    s.setFMUstate(state)
    assert np.array_equal(first, run(s, 2.0, 30))
    other, _ = new_gnc("other")
    other.setFMUstate(other.deSerializeFMUstate(blob))
    assert np.array_equal(first, run(other, 2.0, 30))
    # the burn came and went in that window: the state held the phase
    assert first[:, 0].max() == 800.0 and first[-1, 0] == 0.0
    s.freeFMUstate(state)
