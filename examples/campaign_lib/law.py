"""The IOD capture law a host drives the `iod` scene with (the scene has no
timeline), one communication step of `h_s` at a time:

shoot at t = 0; when `contact.impact` latches, wait `close_delay_s`; reel
`winch[1..4].reeled` at `winch_m_s` while `net.closing_tension_max` is below
`stall_n` (event-driven closing, paper 4.2), to `reel_m` of each span; once
every winch has reeled `reel_m` (or `close_max_s` after the closing started)
set `thrust` = `thrust_n` for `tow_s`. The same law as tests/iod_capture.rs.

The host may also switch the integrator when the tow begins
(`tow_method`, `tow_step_s`: the tunable `solver.method` and `solver.step`;
IMPLICIT_TOW, the demo's, is the implicit scheme at 3 ms): the capture
needs verlet's small steps, the tow does not (tests/iod_capture.rs holds
the result to the same assertions that way). A campaign varies them as
any host setting.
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
    tow_method: int = 0  # solver.method from the tow on: 0 keeps the integrator, 1 the scene's, 2-5 verlet .. implicit
    tow_step_s: float = 0.0  # solver.step from the tow on (with tow_method; 0: the scene's or automatic)

    def __post_init__(self):
        for name in ("h_s", "winch_m_s", "reel_m", "impact_timeout_s"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"host.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("close_delay_s", "close_max_s", "tow_s", "stall_n", "tow_step_s"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"host.{name} must be >= 0, got {getattr(self, name)!r}")
        if self.tow_method not in range(0, 6) or self.tow_method != int(self.tow_method):
            raise ValueError(f"host.tow_method must be 0 (keep) or a solver.method 1-5, got {self.tow_method!r}")

    @classmethod
    def names(cls):
        return [f.name for f in fields(cls)]


# the demo's tow integrator (replace(law, **IMPLICIT_TOW)): implicit (solver.method 5) at 3 ms steps
IMPLICIT_TOW = {"tow_method": 5, "tow_step_s": 3e-3}


class CaptureHost:
    """The law's state on one FMU2Slave: call `command(t)` before each
    doStep from t; it returns False once the tow is over."""

    def __init__(self, fmu, vr, law, winches=True, name="iod", n_winches=4):
        self.fmu, self.vr, self.law, self.name = fmu, vr, law, name
        self.switched = law.tow_method == 0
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
        if not self.switched:
            self.fmu.setReal([self.vr["solver.step"]], [self.law.tow_step_s])
            self.fmu.setInteger([self.vr["solver.method"]], [int(self.law.tow_method)])
            self.switched = True

    def towing(self):
        return self.t_tow is not None

    def _reel(self, t, t_close):
        f, vr, law = self.fmu, self.vr, self.law
        if self.winches and f.getReal([vr["net.closing_tension_max"]])[0] < law.stall_n:
            self.reeled = min(law.reel_m, self.reeled + law.winch_m_s * law.h_s)
            f.setReal(self.winches, [self.reeled] * len(self.winches))
        if not self.winches or self.reeled >= law.reel_m or t >= t_close + law.close_max_s:
            self.t_tow = t
