"""libcosim (through libcosimpy, which ships libcosimc in its wheel) loads
the FMU twice in one execution, steps both slaves and reads their outputs:
a second FMI host, independent of fmpy, agrees with the FMU's contract."""

import math

import pytest

cosim = pytest.importorskip("libcosimpy.CosimExecution")
from libcosimpy.CosimEnums import CosimExecutionState  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

NS = 1_000_000_000  # libcosim counts time in nanoseconds


def test_two_slaves_in_one_execution_step_and_report(fmu_path, vr, capfd):
    log_output_level(CosimLogLevel.INFO)
    ex = cosim.CosimExecution.from_step_size(step_size=int(0.01 * NS))
    a = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="tug_stiff"))
    b = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="tug_soft"))
    assert (a, b) == (0, 1) and ex.num_slaves() == 2
    names = {v.name.decode(): v.reference for v in ex.slave_variables(a)}
    assert names["tether.tension"] == vr["tether.tension"]
    for s in (a, b):
        assert ex.string_initial_value(s, vr["scene"], "tug")
        assert ex.real_initial_value(s, vr["thrust"], 800.0)
    assert ex.real_initial_value(b, vr["tether.youngs_modulus"], 8e9)
    observer = CosimObserver.create_last_value()
    assert ex.add_observer(observer)
    assert ex.step(100), "libcosim failed to step the two slaves"
    assert ex.status().current_time == 100 * int(0.01 * NS)
    assert ex.status().state == CosimExecutionState.STOPPED.value
    refs = [vr["tether.tension"], vr["rel.distance"], vr["energy.kinetic"]]
    ta, da, ka = observer.last_real_values(a, refs)
    tb, db, kb = observer.last_real_values(b, refs)
    print(f"libcosim after 1 s: stiff T = {ta:.3f} N d = {da:.6f} m; soft T = {tb:.3f} N d = {db:.6f} m")
    for x in (ta, da, ka, tb, db, kb):
        assert math.isfinite(x)
    # both tethers pull, the softer one stretches more
    assert ta > 0.0 and tb > 0.0
    assert 101.5 < da < db
    out, err = capfd.readouterr()
    print(out, err)
