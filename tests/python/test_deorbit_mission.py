"""The paper's section 4.1 end to end through libcosim (examples/deorbit_figures.py):
the 1300 s burn of the `deorbit` preset under the GNC FMU and the coast to
the 120 km interface, and the same burn without post-burn recovery. The
figures the paper gives, within stated bounds; the impulsive estimate
against the issue's independent value (160 m/s gives -1.69 deg)."""

import sys

import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples"))
import deorbit_figures  # noqa: E402


@pytest.fixture(scope="module")
def fig():
    pytest.importorskip("libcosimpy.CosimExecution")
    rows, quiet, wall = deorbit_figures.mission(0.1, 120e3)
    f = deorbit_figures.figures(rows, quiet, 120e3)
    print(f"libcosim {rows[-1]['time']:.0f} s in {wall:.1f} s wall: {f}")
    return f


def test_the_impulsive_estimate_matches_the_published_one():
    assert abs(deorbit_figures.impulsive_fpa(160.0) - (-1.69)) < 0.005
    assert deorbit_figures.impulsive_fpa(0.0) == 0.0
    assert abs(deorbit_figures.equivalent_impulse(-1.69) - 160.0) < 0.2


def test_the_burn_gives_the_papers_delta_v_and_propellant(fig):
    # 800 N for 1300 s on 6300 kg (Table 2) is 169.6 m/s by the rocket
    # equation; the paper's 160 m/s is the same burn's effect as an impulse
    assert abs(fig["delta_v_m_s"] - fig["delta_v_rocket_equation_m_s"]) < 0.5
    assert abs(fig["delta_v_m_s"] - 169.6) < 1.0
    assert abs(fig["propellant_burn_kg"] - 330.0) < 5.0
    assert abs(fig["delta_v_equivalent_impulse_m_s"] - 160.0) < 8.0


def test_the_interface_is_reached_steeply_enough(fig):
    # the paper: -1.6 deg at 120 km, within the -1.5 to -2.5 deg window; the
    # finite burn is shallower than the same delta-v as an impulse
    fpa = fig["fpa_at_interface_deg"]
    assert -2.5 < fpa < -1.5 and abs(fpa - (-1.6)) < 0.25, fpa
    assert fpa > fig["fpa_impulsive_deg"]


def test_losses_and_tension_through_the_burn(fig):
    assert fig["thrust_loss_max_with_transient_n"] < 7.0 and fig["thrust_loss_max_n"] < 1.0
    assert fig["thrust_loss_equilibrium_n"] < 1.0
    assert fig["tension_min_burn_n"] > 0.0
    # the two-mass line of the run's own masses, not a recorded figure
    assert abs(fig["tension_mean_burn_n"] / fig["tension_two_mass_n"] - 1.0) < 0.1


def test_recovery_keeps_the_bodies_apart_and_without_it_they_close_in(fig):
    assert fig["body_distance_min_recovery_m"] > 80.0
    assert fig["body_distance_min_no_recovery_m"] < 25.0
