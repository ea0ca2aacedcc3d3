"""Fixed point against the net link in the de-orbit burn (examples/deorbit_link.py):
the same stack with the target tumbling at [1, -5, 1] deg/s under the GNC
FMU. Held at a fixed point, the target's angular momentum across the tow
line settles into a limit cycle well above the initial tumble (tail
wagging); held in the closed net, friction damps it (paper sections 3.1,
4.1). Through the fmpy master, a 300 s burn: the net's wagging is one
chaotic trajectory, and after 150 s its mean over the last 60 s ranged
from 0.03 to 0.15 of the burn's peak as the slow-force interval went from
10 to 9.5 ms (before and after the gravity kicks); after 300 s it is
0.04-0.06, against the bound 0.1."""

import sys

import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples"))
import deorbit_link  # noqa: E402

BURN_S = 300.0


@pytest.fixture(scope="module")
def runs():
    out = {}
    for scene in ("deorbit_tumbling", "deorbit_net"):
        rows, wall, closing = deorbit_link.link_run(scene, BURN_S)
        out[scene] = (rows, deorbit_link.summary(rows, BURN_S), closing)
        print(f"{scene}: {wall['total']:.1f} s wall, {out[scene][1]}")
    return out


def test_the_fixed_point_wags_the_tail(runs):
    _, s, _ = runs["deorbit_tumbling"]
    assert s["h_cross_end"] > 3.0 * s["h_cross_start"], s
    assert s["rate_last_60s"] > 0.8 * s["rate_first_60s"], s


def test_the_net_holds_the_target_and_its_friction_damps_the_wagging(runs):
    rows, s, closing = runs["deorbit_net"]
    fixed = runs["deorbit_tumbling"][1]
    assert closing.t_impact is not None and closing.reeled == deorbit_link.REEL_M
    late = [r for r in rows if r["time"] > rows[-1]["time"] - 60.0]
    assert min(r["contact.count"] for r in late) > 0, "the target left the net"
    assert s["h_cross_end"] < 0.1 * s["h_cross_max_burn"], s
    assert s["h_cross_end"] < 0.25 * fixed["h_cross_end"], (s, fixed)
    assert s["rate_last_60s"] < 0.6 * s["rate_first_60s"], s
