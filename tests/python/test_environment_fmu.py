"""The orbital environment seen by a host: the deorbit preset's propellant,
mass, density, sunlight and environment work through the FMU's outputs,
and the tug preset (no environment, no propulsion) showing none of them."""

import numpy as np
from conftest import free
from test_slave import H, start

G0 = 9.80665  # standard gravity [m/s^2]
ISP_MAIN_S = 321.0  # deorbit preset: chaser.propulsion.main_isp_s
WET_KG = 1300.0  # deorbit preset: chaser.mass_kg


def outputs_after(slave, vr, names, n):
    """`names` -> value after n communication steps of H."""
    for k in range(n):
        slave.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    return dict(zip(names, slave.getReal([vr[x] for x in names])))


NAMES = [
    "chaser.mass",
    "chaser.propellant_used",
    "environment.density",
    "environment.sunlight",
    "energy.environment_work",
]


def test_the_deorbit_burn_uses_propellant_and_meets_the_atmosphere(new_slave, vr):
    s, _ = new_slave("deorbit")
    start(s, vr, scene="deorbit", reals={"thrust": 800.0})
    # the body's lumped mass: the wet chaser and its share of the tether
    m0 = s.getReal([vr["chaser.mass"]])[0]
    assert WET_KG < m0 < WET_KG + 0.1
    o = outputs_after(s, vr, NAMES, 200)
    free(s)
    used = 800.0 * 2.0 / (ISP_MAIN_S * G0)  # F t / (Isp g0) [kg]
    assert abs(o["chaser.propellant_used"] / used - 1.0) < 1e-9
    assert abs(o["chaser.mass"] - (m0 - used)) < 1e-9
    # NRLMSISE-00 at 600 km, F10.7 = 118: of order 1e-13 kg/m^3
    assert 1e-14 < o["environment.density"] < 1e-12
    # the dawn-dusk orbit at the equinox is in sunlight
    assert o["environment.sunlight"] == 1.0
    # drag (~3e-4 N at 7.5 km/s) took a few joules in 2 s
    assert -50.0 < o["energy.environment_work"] < -0.5


def test_a_scene_without_environment_or_propulsion_shows_none(new_slave, vr):
    s, _ = new_slave("tug")
    start(s, vr, scene="tug", reals={"thrust": 800.0})
    m0 = s.getReal([vr["chaser.mass"]])[0]
    o = outputs_after(s, vr, NAMES, 50)
    free(s)
    assert o == {
        "chaser.mass": m0,
        "chaser.propellant_used": 0.0,
        "environment.density": 0.0,
        "environment.sunlight": 1.0,
        "energy.environment_work": 0.0,
    }
    assert np.isfinite(list(o.values())).all()
