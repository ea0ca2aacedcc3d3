"""The IOD capture law a host drives the `iod` scene with (the scene has no
timeline), one communication step of `h_s` at a time:

shoot at t = 0; when `contact.impact` latches, wait `close_delay_s`; reel
`winch[1..4].reeled` at `winch_m_s` while `net.closing_tension_max` is below
`stall_n` (event-driven closing, paper 4.2), to `reel_m` of each span; once
every winch has reeled `reel_m` (or `close_max_s` after the closing started)
set `thrust` = `thrust_n` for `tow_s`. The same law as tests/iod_capture.rs.

A host may also switch the integrator when the tow begins (`tow_solver`:
`solver.method` and `solver.step`, tunable between steps): the capture
needs verlet's small steps, the tow does not (tests/iod_capture.rs shows
the result holding with the tow under the implicit scheme at 3 ms).
"""

from dataclasses import dataclass, fields


class CaptureFailed(AssertionError):
    """The law cannot go on (no impact in time)."""


@dataclass(frozen=True)
class CaptureLaw:
    h_s: float = 0.05  # communication step
    close_delay_s: float = 0.8  # after impact (paper 4.2: a delay set by the net-target geometry)
    winch_m_s: float = 0.4  # winch reeling speed
    reel_m: float = 1.6  # per span of 2 m: ring 1.6 m, shorter than the cube's 2 m girth
    stall_n: float = 2.0  # the winches stop while the ring tension is above this
    close_max_s: float = 15.0  # tow anyway if the ring has not closed by then
    thrust_n: float = 15.0  # Table 1
    tow_s: float = 400.0  # Table 1
    impact_timeout_s: float = 10.0  # give up if the net has not hit by then

    def __post_init__(self):
        for name in ("h_s", "winch_m_s", "reel_m", "impact_timeout_s"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"host.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("close_delay_s", "close_max_s", "tow_s", "stall_n"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"host.{name} must be >= 0, got {getattr(self, name)!r}")

    @classmethod
    def names(cls):
        return [f.name for f in fields(cls)]


# the integrator the demo switches to for the tow: implicit (solver.method 5) at 3 ms steps
IMPLICIT_TOW = {"solver.method": 5, "solver.step": 3e-3}


class CaptureHost:
    """The law's state on one FMU2Slave: call `command(t)` before each
    doStep from t; it returns False once the tow is over. `tow_solver`
    (`solver.method`, `solver.step` -> value, e.g. IMPLICIT_TOW) is set
    when the tow begins; None keeps the scene's integrator throughout."""

    def __init__(self, fmu, vr, law, winches=True, name="iod", n_winches=4, tow_solver=None):
        self.fmu, self.vr, self.law, self.name = fmu, vr, law, name
        self.tow_solver = dict(tow_solver or {})
        unknown = set(self.tow_solver) - {"solver.method", "solver.step"}
        if unknown:
            raise ValueError(f"tow_solver: {sorted(unknown)}: expected solver.method and solver.step")
        self.winches = [vr[f"winch[{k}].reeled"] for k in range(1, n_winches + 1)] if winches else []
        self.t_impact = None if winches else 0.0  # without a ring, tow at once
        self.t_tow = None
        self.reeled = 0.0

    def command(self, t):
        f, vr, law = self.fmu, self.vr, self.law
        if self.t_impact is None and f.getBoolean([vr["contact.impact"]])[0]:
            self.t_impact = t
        if self.t_impact is not None:
            t_close = self.t_impact + law.close_delay_s
            if self.t_tow is None and t >= t_close:
                self._reel(t, t_close)
            if self.t_tow is not None:
                if t - self.t_tow >= law.tow_s - 1e-9:
                    return False
                self._switch_solver()
                f.setReal([vr["thrust"]], [law.thrust_n])
        if self.t_impact is None and t >= law.impact_timeout_s:
            raise CaptureFailed(f"{self.name}: no impact in {law.impact_timeout_s:g} s")
        return True

    def _switch_solver(self):
        """The tow's integrator, once; the step first, so that the method
        starts at it."""
        if "solver.step" in self.tow_solver:
            self.fmu.setReal([self.vr["solver.step"]], [self.tow_solver["solver.step"]])
        if "solver.method" in self.tow_solver:
            self.fmu.setInteger([self.vr["solver.method"]], [self.tow_solver["solver.method"]])
        self.tow_solver = {}

    def towing(self):
        return self.t_tow is not None

    def _reel(self, t, t_close):
        f, vr, law = self.fmu, self.vr, self.law
        if self.winches and f.getReal([vr["net.closing_tension_max"]])[0] < law.stall_n:
            self.reeled = min(law.reel_m, self.reeled + law.winch_m_s * law.h_s)
            f.setReal(self.winches, [self.reeled] * len(self.winches))
        if not self.winches or self.reeled >= law.reel_m or t >= t_close + law.close_max_s:
            self.t_tow = t
