"""Stress of the FMU with contact, through fmpy's FMU2Slave: a capture scene
file (the IOD net of Table 1 shot at a 0.5 m box 2 m ahead, contact,
friction, closing ring) written to a temp dir and passed as the `scene`
parameter. contact.impact latches, contact.count > 0 in contact, the contact
outputs stay finite, a 1 s communication step works, the winch inputs act on
the bullets, a winch command beyond the stored thread is clamped with a
logged warning, and a NaN input is refused."""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

BULLET = """
[[bullet]]
mass_kg = 0.07
inertia_kg_m2 = [2e-5, 2e-5, 1e-5]
node = {node}
speed_m_s = 2.0
divergence_deg = 30.0
"""

SCENE = (
    """
name = "capture-stress"
effects = ["contact", "friction"]
[contact]
node_radius_m = 0.01
stiffness_n_m1_5 = 500.0
hysteresis_alpha_s_m = 0.5
friction_mu = 0.1
friction_v_s_m_s = 1e-4
[chaser]
mass_kg = 150.0
inertia_kg_m2 = [25.0, 25.0, 25.0]
size_m = [1.0, 1.0, 1.0]
tether_point_body_m = [0.0, 0.5, 0.0]
[target]
mass_kg = 83.0
inertia_kg_m2 = [3.458, 3.458, 3.458]
size_m = [0.5, 0.5, 0.5]
[target.initial]
r_m = [0.0, 2.8, 0.0]
omega_body_deg_s = [1.0, -5.0, 1.0]
[tether]
length_m = 5.0
segments = 10
diameter_m = 0.002
youngs_modulus_pa = 25e9
density_kg_m3 = 1390.0
segment_damping_ratio = 0.3
from = "chaser"
to = "net"
[net]
topology = "planar"
size_m = 2.0
mesh_m = 0.2
mass_kg = 0.14
youngs_modulus_pa = 25e9
density_kg_m3 = 1390.0
damping_ratio = 0.3
[net.threads]
perimeter_diameter_m = 0.002
median_diameter_m = 0.002
other_diameter_m = 0.0005
[net.initial]
center_m = [0.0, 0.55, 0.0]
shoot_axis = [0.0, 1.0, 0.0]
fold_scale = 0.1
[net.closing]
diameter_m = 0.001
"""
    + "".join(BULLET.format(node=n) for n in (0, 10, 110, 120))
    + """
[integrator]
method = "verlet"
"""
)

FORCE = [f"contact.force[{k}]" for k in (1, 2, 3)]
TORQUE = [f"contact.torque[{k}]" for k in (1, 2, 3)]
BULLETS = [f"bullet[{b}].r_lvlh[{k}]" for b in (1, 2, 3, 4) for k in (1, 2, 3)]


@pytest.fixture(scope="module")
def scene_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("scene") / "capture_stress.toml"
    path.write_text(SCENE)
    return str(path)


def start(slave, vr, scene_file):
    slave.setString([vr["scene"]], [scene_file])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()


def contact_state(slave, vr):
    force = slave.getReal([vr[n] for n in FORCE + TORQUE])
    count = slave.getInteger([vr["contact.count"]])[0]
    impact = slave.getBoolean([vr["contact.impact"]])[0]
    return np.array(force), count, bool(impact)


def test_impact_latches_count_rises_and_contact_outputs_stay_finite(new_slave, vr, scene_file):
    s, _ = new_slave()
    start(s, vr, scene_file)
    h, t = 0.05, 0.0
    first = None
    counts = []
    while t < 3.5 - 1e-9:
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        f, count, impact = contact_state(s, vr)
        assert np.all(np.isfinite(f)), f"non-finite contact output at {t} s: {f}"
        assert count >= 0
        counts.append(count)
        if first is None:
            # nothing touches before the net flies the 2 m
            assert not impact or count > 0 or t > 1.5, f"impact at {t} s without contact"
            if impact:
                first = t
        else:
            assert impact, f"contact.impact dropped at {t} s after latching at {first} s"
    assert first is not None and 1.5 < first < 2.5, f"first impact at {first} s"
    assert max(counts) > 0, "contact.count never positive"
    assert np.max(np.abs(contact_state(s, vr)[0][:3])) < 1e3


def test_a_1_s_communication_step_works_in_contact(new_slave, vr, scene_file):
    s, log = new_slave()
    start(s, vr, scene_file)
    outs = [vr[n] for n in FORCE + TORQUE + BULLETS + ["energy.kinetic", "tether.tension"]]
    for k in range(5):
        s.doStep(currentCommunicationPoint=float(k), communicationStepSize=1.0)
        assert np.all(np.isfinite(s.getReal(outs))), f"non-finite output at {k + 1} s"
    _, count, impact = contact_state(s, vr)
    assert impact, "the net reached the target within 5 s"
    assert not any(r[1] >= 3 for r in log.records), log.text()


def run_with_winch(new_slave, vr, scene_file, reel_m, t_reel=1.5, t_end=2.0, h=0.05):
    s, log = new_slave()
    start(s, vr, scene_file)
    t = 0.0
    while t < t_end - 1e-9:
        if abs(t - t_reel) < 1e-9:
            s.setReal([vr[f"winch[{k}].reeled"] for k in (1, 2, 3, 4)], [reel_m] * 4)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    return s, log, np.array(s.getReal([vr[n] for n in BULLETS])).reshape(4, 3)


def test_winch_inputs_pull_the_bullets_together(new_slave, vr, scene_file):
    # the net is open at 1.5 s: reeling 1 m of each 2 m span pulls the mouth in
    _, _, free = run_with_winch(new_slave, vr, scene_file, 0.0)
    _, log, reeled = run_with_winch(new_slave, vr, scene_file, 1.0)
    assert np.all(np.isfinite(reeled))

    def spread(b):
        c = b.mean(axis=0)
        return np.linalg.norm(b - c, axis=1).mean()

    print(f"mouth radius free {spread(free)} m, reeled {spread(reeled)} m")
    assert spread(reeled) < spread(free) - 0.05, (spread(free), spread(reeled))
    assert not any(r[1] >= 1 for r in log.records if "winch" in r[3]), log.text()


def test_winch_command_beyond_the_stored_thread_is_clamped_with_a_warning(new_slave, vr, scene_file):
    # each span stores 2 m; 5 m is beyond it
    s, log, bullets = run_with_winch(new_slave, vr, scene_file, 5.0, t_reel=0.5, t_end=1.0)
    assert np.all(np.isfinite(bullets))
    warnings = [r for r in log.records if r[1] == 1 and "winch" in r[3]]
    print("\n".join(r[3] for r in warnings))
    assert warnings, f"no warning logged: {log.text()}"
    assert s.getReal([vr["winch[1].reeled"]])[0] == 5.0, "the input keeps the host's value"


@pytest.mark.parametrize("name", ["winch[1].reeled", "thrust", "rcs.force[2]"])
def test_nan_input_is_refused(new_slave, vr, scene_file, name):
    s, log = new_slave()
    start(s, vr, scene_file)
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.05)
    log.clear()
    with pytest.raises(FMICallException) as e:
        s.setReal([vr[name]], [math.nan])
    assert e.value.status >= 3
    assert name in log.text(), log.text()
    # the instance goes on with the previous inputs
    s.doStep(currentCommunicationPoint=0.05, communicationStepSize=0.05)
    assert np.all(np.isfinite(s.getReal([vr[n] for n in BULLETS])))
