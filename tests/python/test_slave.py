"""The FMU driven call by call through fmpy's FMU2Slave: instances are
independent, FMU states round-trip bit for bit, reset returns to t = 0, and
every misuse returns an error status with a logged message naming the
function or variable, while the Python process goes on."""

import math

import numpy as np
import pytest
from conftest import ROOT, Log, free
from fmpy.fmi1 import FMICallException

H = 0.01  # communication step [s]


def real_outputs(md):
    return [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def start(slave, vr, scene="tug", reals=None, strings=None):
    """Parameters and inputs (`name -> value`) set before initialization, then t = 0."""
    slave.setString([vr["scene"]], [scene])
    for name, value in (strings or {}).items():
        slave.setString([vr[name]], [value])
    for name, value in (reals or {}).items():
        slave.setReal([vr[name]], [value])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()


def run(slave, vrs, t0, n):
    """n steps of H from t0; outputs after each step as an (n, len(vrs)) array."""
    rows = []
    for k in range(n):
        slave.doStep(currentCommunicationPoint=t0 + k * H, communicationStepSize=H)
        rows.append(slave.getReal(vrs))
    return np.array(rows)


def test_two_instances_are_independent_and_equal_their_single_runs(new_slave, vr, model_description):
    outs = real_outputs(model_description)
    params = [{"thrust": 800.0}, {"thrust": 800.0, "tether.youngs_modulus": 8e9}]
    a, _ = new_slave("a")
    b, _ = new_slave("b")
    start(a, vr, reals=params[0])
    start(b, vr, reals=params[1])
    together = [[], []]
    for k in range(100):
        for s, rows in zip((a, b), together):
            s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            rows.append(s.getReal(outs))
    together = [np.array(r) for r in together]
    free(a), free(b)
    ten = outs.index(vr["tether.tension"])
    # a softer tether must change the result, or this test proves nothing
    assert np.max(np.abs(together[0][:, ten] - together[1][:, ten])) > 1.0
    for p, rows in zip(params, together):
        alone, _ = new_slave("alone")
        start(alone, vr, reals=p)
        single = run(alone, outs, 0.0, 100)
        free(alone)
        assert np.array_equal(single, rows), "an instance's result depends on another instance"


def test_fmu_state_and_serialized_state_continue_bit_identically(new_slave, vr, model_description):
    outs = real_outputs(model_description)
    s, _ = new_slave("s")
    start(s, vr, reals={"thrust": 800.0})
    run(s, outs, 0.0, 50)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    first = run(s, outs, 0.5, 50)
    s.setFMUstate(state)
    again = run(s, outs, 0.5, 50)
    assert np.array_equal(first, again)
    # the serialized state into a fresh instance
    other, _ = new_slave("other")
    start(other, vr, reals={"thrust": 800.0})
    other.setFMUstate(other.deSerializeFMUstate(blob))
    assert np.array_equal(first, run(other, outs, 0.5, 50))
    s.freeFMUstate(state)


def test_reset_returns_to_t0_outputs(new_slave, vr, model_description):
    outs = real_outputs(model_description)
    s, _ = new_slave("s")
    start(s, vr, reals={"thrust": 800.0})
    at0 = np.array(s.getReal(outs))
    later = run(s, outs, 0.0, 30)[-1]
    assert not np.array_equal(at0, later)
    s.reset()
    start(s, vr, reals={"thrust": 800.0})
    assert np.array_equal(np.array(s.getReal(outs)), at0)
    assert np.array_equal(run(s, outs, 0.0, 30)[-1], later)


def expect_error(log, call, *words):
    """`call` must fail with status error/fatal, and the log must name each of `words`."""
    log.clear()
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status >= 3, e.value
    text = log.text()
    print(f"{e.value}: {text}")
    for w in words:
        assert w in text, f"log does not mention {w!r}: {text!r}"
    assert any(r[1] >= 3 for r in log.records), "no message with status error"


def test_do_step_before_initialization_is_an_error(new_slave):
    s, log = new_slave()
    expect_error(log, lambda: s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H), "fmi2DoStep")


@pytest.mark.parametrize("h", [0.0, -0.01, math.nan])
def test_non_positive_step_is_an_error(new_slave, vr, h):
    s, log = new_slave()
    start(s, vr)
    expect_error(log, lambda: s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h), "fmi2DoStep")


def test_wrong_communication_point_is_an_error(new_slave, vr):
    s, log = new_slave()
    start(s, vr)
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    expect_error(log, lambda: s.doStep(currentCommunicationPoint=0.5, communicationStepSize=H), "fmi2DoStep")


def test_nan_input_is_an_error(new_slave, vr):
    s, log = new_slave()
    start(s, vr)
    expect_error(log, lambda: s.setReal([vr["thrust"]], [math.nan]), "fmi2SetReal", "thrust")


def bad_scene_file(tmp_path):
    text = (ROOT / "src" / "scene" / "presets" / "tug.toml").read_text()
    assert "youngs_modulus_pa = 32e9" in text
    p = tmp_path / "negative.toml"
    p.write_text(text.replace("youngs_modulus_pa = 32e9", "youngs_modulus_pa = -32e9"))
    return str(p)


@pytest.mark.parametrize("kind", ["unknown preset", "missing file", "negative stiffness"])
def test_bad_scene_fails_exit_initialization(new_slave, vr, tmp_path, kind):
    scene, word = {
        "unknown preset": ("no_such_preset", "no_such_preset"),
        "missing file": (str(tmp_path / "missing.toml"), "missing.toml"),
        "negative stiffness": (bad_scene_file(tmp_path), "youngs_modulus_pa"),
    }[kind]
    s, log = new_slave()
    s.setString([vr["scene"]], [scene])
    s.setupExperiment(startTime=0.0)
    try:
        s.enterInitializationMode()
    except FMICallException:
        pytest.fail("the scene must be read at exitInitializationMode, not before")
    expect_error(log, s.exitInitializationMode, "fmi2ExitInitializationMode", word)


def test_corrupted_serialized_state_is_an_error(new_slave, vr):
    s, log = new_slave()
    start(s, vr, reals={"thrust": 800.0})
    state = s.getFMUstate()
    blob = bytearray(s.serializeFMUstate(state))
    s.freeFMUstate(state)
    truncated = bytes(blob[: len(blob) // 2])
    expect_error(log, lambda: s.deSerializeFMUstate(truncated), "fmi2DeSerializeFMUstate")
    flipped = bytearray(blob)
    for k in range(0, min(64, len(flipped))):
        flipped[k] ^= 0xFF
    expect_error(log, lambda: s.deSerializeFMUstate(bytes(flipped)), "fmi2DeSerializeFMUstate")
    # the instance still works after the refused states
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)


def test_wrong_guid_instantiate_returns_null(new_slave):
    log = Log()
    with pytest.raises(Exception, match="Failed to instantiate model"):
        new_slave(guid="{00000000-0000-0000-0000-000000000000}", log=log)
    assert "fmi2Instantiate" in log.text() and "GUID" in log.text().upper(), log.text()
