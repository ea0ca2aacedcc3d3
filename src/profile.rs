//! Opt-in split of the run time by stage, for benchmarks
//! (`Simulation::set_stage_profile`). Off, it costs one branch per stage
//! per evaluation, never per node.

use std::time::Instant;

/// Seconds of the monotonic clock (cheap, vDSO) per stage, accumulated
/// since profiling was switched on.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageProfile {
    /// Right-hand-side evaluations timed.
    pub rhs_calls: u64,
    /// Stage 1, point kinematics \[s\].
    pub kinematics_s: f64,
    /// Stage 2, thread tensions \[s\].
    pub tension_s: f64,
    /// Stage 3 without contact: gravity, J2, gradient, chaser inputs \[s\].
    pub other_stages_s: f64,
    /// Contact broad phase: drift bound, tree queries, refits \[s\].
    pub broad_s: f64,
    /// Contact narrow phase, normal law and friction, self contact \[s\].
    pub narrow_s: f64,
    /// Stages 4-5: attachments onto bodies, derivatives \[s\].
    pub derivatives_s: f64,
    /// Stability bound of verlet, once per macro step \[s\].
    pub stable_step_s: f64,
    /// Locally implicit contact kicks and body-rate kicks \[s\].
    pub kicks_s: f64,
    /// Everything inside `Simulation::advance_to` \[s\].
    pub advance_s: f64,
    /// Broad-phase tree queries (a shape body re-queries when its candidate cache expires).
    pub broad_queries: u64,
    /// Queries answered by the fat root alone (O(1)).
    pub broad_root_misses: u64,
    /// Tree refits (O(N) each).
    pub broad_refits: u64,
    /// Candidate points handed to the narrow phase.
    pub narrow_points: u64,
}

impl StageProfile {
    /// Sum of the timed stages, without `advance_s` \[s\].
    pub fn total_s(&self) -> f64 {
        self.kinematics_s
            + self.tension_s
            + self.other_stages_s
            + self.broad_s
            + self.narrow_s
            + self.derivatives_s
            + self.stable_step_s
            + self.kicks_s
    }
}

/// A stopwatch that reads the clock only when profiling.
pub struct Lap(Option<Instant>);

impl Lap {
    /// Started now when `on`, else a stopwatch that always reads 0.
    #[inline]
    pub fn start(on: bool) -> Self {
        Lap(on.then(Instant::now))
    }

    /// Seconds since the start or the previous lap (0 when off).
    #[inline]
    pub fn lap(&mut self) -> f64 {
        match &mut self.0 {
            Some(t) => {
                let now = Instant::now();
                let d = now.duration_since(*t).as_secs_f64();
                *t = now;
                d
            }
            None => 0.0,
        }
    }
}
