"""The edge of the FMI contract (issue 13): Error and Warning statuses come
with their message whatever fmi2SetDebugLogging says; a forged FMU state
(valid checksum, but mode Fatal, a NaN in the state, a time that does not
match) is refused by name; restoring a state does not replay the warnings
it was taken with."""

import math
import struct

import pytest
from conftest import Log
from fmpy.fmi1 import FMICallException
from test_slave import H, expect_error, start

WARNING, ERROR = 1, 3
FNV_OFFSET, FNV_PRIME = 0xCBF29CE484222325, 0x100000001B3


def fnv1a64(data: bytes) -> int:
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def frame(blob: bytes):
    """Offsets of the adapter's framing: mode, the three times, the payload."""
    guid_len = struct.unpack_from("<I", blob, 12)[0]
    mode = 16 + guid_len
    return {"mode": mode, "t_host": mode + 4, "t_start": mode + 12, "t_stop": mode + 20, "payload": mode + 36}


def forged(blob: bytes, offset: int, fmt: str, value) -> bytes:
    """`blob` with one field rewritten and its checksum made valid again."""
    b = bytearray(blob[:-8])
    struct.pack_into(fmt, b, offset, value)
    return bytes(b) + struct.pack("<Q", fnv1a64(bytes(b)))


def test_errors_and_warnings_reach_the_host_with_debug_logging_off(new_slave, vr):
    s, log = new_slave(logging_on=False)
    s.setDebugLogging(False, [])
    start(s, vr)
    assert not any(r[1] == 0 for r in log.records), f"debug messages with logging off: {log.records}"
    # tug has no closing winch: a command is a warning
    s.setReal([vr["winch[1].reeled"]], [0.5])
    assert any(r[1] == WARNING and "winch[1].reeled" in r[3] for r in log.records), log.records
    log.clear()
    with pytest.raises(FMICallException):
        s.setReal([vr["thrust"]], [math.nan])
    assert any(r[1] >= ERROR and "thrust" in r[3] for r in log.records), log.records
    # and OK messages stay off
    log.clear()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    assert log.records == [], log.records


@pytest.fixture
def blob(new_slave, vr):
    s, _ = new_slave("source")
    start(s, vr, reals={"thrust": 800.0})
    for k in range(3):
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    state = s.getFMUstate()
    data = bytes(s.serializeFMUstate(state))
    s.freeFMUstate(state)
    return data


def restore(slave, data):
    slave.setFMUstate(slave.deSerializeFMUstate(data))


def test_a_state_with_a_valid_checksum_but_mode_fatal_is_refused(new_slave, vr, blob):
    s, log = new_slave()
    start(s, vr)
    restore(s, blob)  # the genuine one is fine
    f = frame(blob)
    assert struct.unpack_from("<I", blob, f["mode"])[0] == 2  # StepComplete
    expect_error(log, lambda: s.deSerializeFMUstate(forged(blob, f["mode"], "<I", 5)), "fmi2DeSerializeFMUstate", "Fatal")
    s.doStep(currentCommunicationPoint=3 * H, communicationStepSize=H)


@pytest.mark.parametrize("field,value,word", [("t_host", math.nan, "finite"), ("t_host", 1.0, "does not match"), ("t_start", 5.0, "before its start"), ("t_stop", -1.0, "stop time")])
def test_a_state_whose_times_are_forged_is_refused(new_slave, vr, blob, field, value, word):
    s, log = new_slave()
    start(s, vr)
    expect_error(log, lambda: s.deSerializeFMUstate(forged(blob, frame(blob)[field], "<d", value)), "fmi2DeSerializeFMUstate", word)


def test_a_state_with_a_nan_in_its_vector_is_refused_by_element(new_slave, vr, blob):
    # payload: the parameters (scene, scene.set and output.vtk_dir, each
    # length u64 + UTF-8; 2 u32, 8 f64), winch warned u8, has state u8, then
    # t_s f64, length u64, y
    p = frame(blob)["payload"]
    for _ in range(3):
        p += 8 + struct.unpack_from("<Q", blob, p)[0]
    y0 = p + 2 * 4 + 8 * 8 + 1 + 1 + 8 + 8
    bad = forged(blob, y0, "<d", math.nan)
    s, log = new_slave()
    start(s, vr)
    expect_error(log, lambda: restore(s, bad), "fmi2SetFMUstate", "non-finite state", "position")
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)


def test_restoring_a_state_does_not_replay_its_warnings(new_slave, vr):
    s, log = new_slave()
    start(s, vr, scene="iod")
    s.setReal([vr["winch[1].reeled"]], [99.0])  # beyond the span: clamped, with a warning
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    assert any(r[1] == WARNING and "winch" in r[3] for r in log.records), log.records
    state = s.getFMUstate()
    data = bytes(s.serializeFMUstate(state))
    s.doStep(currentCommunicationPoint=H, communicationStepSize=H)
    log.clear()
    s.setFMUstate(state)
    assert not any(r[1] >= WARNING for r in log.records), log.records
    s.freeFMUstate(state)
    # a fresh instance of the same scene restores it silently too
    other, other_log = new_slave("other")
    start(other, vr, scene="iod")
    other_log.clear()
    restore(other, data)
    assert not any(r[1] >= WARNING for r in other_log.records), other_log.records
    other.doStep(currentCommunicationPoint=H, communicationStepSize=H)


def test_a_large_start_time_keeps_the_communication_point_check_tight(new_slave, vr):
    # at t = 1e9 s a relative 1e-9 would let a 0.5 s mismatch pass; the
    # tolerance is tied to the step (1e-3 of it) and to the spacing of t
    ref, _ = new_slave("ref")
    start(ref, vr, reals={"thrust": 800.0})
    s, log = new_slave("late")
    s.setString([vr["scene"]], ["tug"])
    s.setReal([vr["thrust"]], [800.0])
    t0 = 1e9
    s.setupExperiment(startTime=t0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t, h = t0, 0.1
    for k in range(20):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)  # the host's own sums
        ref.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        t += h
    a, b = s.getReal([vr["tether.tension"]])[0], ref.getReal([vr["tether.tension"]])[0]
    assert abs(a - b) <= 1e-6 * abs(b), (a, b)
    expect_error(log, lambda: s.doStep(currentCommunicationPoint=t + 0.5, communicationStepSize=h), "fmi2DoStep", "currentCommunicationPoint")
    expect_error(log, lambda: s.doStep(currentCommunicationPoint=t + 1e-3, communicationStepSize=h), "fmi2DoStep", "currentCommunicationPoint")
    s.doStep(currentCommunicationPoint=t + 2e-6, communicationStepSize=h)  # rounding of the host's sum


@pytest.mark.parametrize("scene", ["tug", "iod"])
def test_outputs_depend_on_the_state_not_on_inputs_set_since(new_slave, vr, model_description, scene):
    # what ModelStructure declares (dependencies=""): no direct feedthrough
    outs = [v.valueReference for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    assert all(u.dependencies == [] for u in model_description.outputs)
    s, _ = new_slave()
    start(s, vr, scene=scene)
    for k in range(3):
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    before = s.getReal(outs)
    s.setReal([vr[n] for n in ("thrust", "rcs.force[1]", "control.torque[3]", "winch[1].reeled")], [800.0, 25.0, 5.0, 0.3])
    after = s.getReal(outs)
    changed = [v.name for v, a, b in zip([v for v in model_description.modelVariables if v.valueReference in outs and v.causality == "output" and v.type == "Real"], before, after) if a != b]
    assert changed == [], changed


def test_a_bad_scene_is_reported_by_the_first_call_that_builds_it_naming_the_parameter(new_slave, vr):
    # libcosim reads outputs in initialization mode: that call reports it
    s, log = new_slave()
    s.setString([vr["scene"]], ["no_such_preset"])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    expect_error(log, lambda: s.getReal([vr["tether.tension"]]), "fmi2GetReal", 'scene = "no_such_preset"', "deorbit")


def test_scene_set_assigns_scene_keys_and_a_bad_one_is_named(new_slave, vr):
    def tension_after_one_step(assignments):
        s, log = new_slave()
        start(s, vr, reals={"thrust": 100.0}, strings={"scene.set": assignments})
        assert s.getString([vr["scene.set"]]) == [assignments.encode()]
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
        return s.getReal([vr["tether.tension"]])[0]

    plain = tension_after_one_step("")
    assert tension_after_one_step("tether.length_m = 100.0") == plain  # the tug preset's own value
    assert tension_after_one_step("tether.length_m = 100.1") != plain
    s, log = new_slave()
    s.setString([vr["scene"]], ["tug"])
    s.setString([vr["scene.set"]], ["tether.youngs_modulus_pa = -5.0"])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    expect_error(log, s.exitInitializationMode, "fmi2ExitInitializationMode", "tether.youngs_modulus_pa = -5", "must be")
    s, log = new_slave()
    s.setString([vr["scene.set"]], ["net.mesh = 0.4"])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    expect_error(log, s.exitInitializationMode, "fmi2ExitInitializationMode", "net.mesh", "unknown field")


def test_the_scene_parameter_lists_every_preset(model_description):
    from conftest import ROOT

    text = next(v for v in model_description.modelVariables if v.name == "scene").description
    presets = sorted(p.stem for p in (ROOT / "src" / "scene" / "presets").glob("*.toml"))
    assert presets and all(p in text for p in presets), (presets, text)


def test_parameters_declare_their_ranges_and_fmi2_set_refuses_values_outside(new_slave, vr, model_description):
    by_name = {v.name: v for v in model_description.modelVariables}
    declared = {n: (by_name[n].min, by_name[n].max) for n in ("solver.method", "solver.rtol", "solver.step", "tether.segments", "tether.youngs_modulus", "tether.damping_ratio")}
    assert declared["solver.rtol"] == ("0", "1") and declared["tether.segments"] == ("0", "100000"), declared
    assert declared["tether.damping_ratio"][0] == "-1" and declared["solver.method"] == ("1", "5"), declared
    s, log = new_slave()
    s.setString([vr["scene"]], ["tug"])
    expect_error(log, lambda: s.setReal([vr["solver.rtol"]], [2.0]), "fmi2SetReal", "solver.rtol = 2", "declared")
    expect_error(log, lambda: s.setReal([vr["solver.rtol"]], [1e-20]), "fmi2SetReal", "solver.rtol", ">= 1e-14")
    expect_error(log, lambda: s.setReal([vr["tether.damping_ratio"]], [-0.5]), "fmi2SetReal", "tether.damping_ratio", "-1")
    expect_error(log, lambda: s.setInteger([vr["tether.segments"]], [-3]), "fmi2SetInteger", "tether.segments = -3")
    expect_error(log, lambda: s.setInteger([vr["solver.method"]], [9]), "fmi2SetInteger", "solver.method = 9")
    s.setReal([vr["solver.rtol"]], [1e-8])
    s.setReal([vr["tether.damping_ratio"]], [-1.0])


def test_a_vector_set_with_one_bad_element_changes_nothing(new_slave, vr):
    s, log = new_slave()
    s.setString([vr["scene"]], ["tug"])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    refs = [vr["thrust"], vr["tether.youngs_modulus"], vr["solver.step"]]
    expect_error(log, lambda: s.setReal(refs, [800.0, 40e9, -1.0]), "fmi2SetReal", "solver.step")
    assert s.getReal(refs) == [0.0, 0.0, 0.0]
    s.setReal(refs, [800.0, 40e9, 1e-3])
    assert s.getReal(refs) == [800.0, 40e9, 1e-3]
