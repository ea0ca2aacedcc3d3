//! The plant behind the FMI adapter: parameters (the scene and its
//! overrides), inputs, the simulation built at `fmi2ExitInitializationMode`
//! and the output cache, as a [`fmi2::Model`] with the table of
//! [`super::variables`].

use super::variables::{self, EnergyTerm, Input, Output, Param, Slot, Start, VARIABLES, Var};
use crate::codec::{Reader, Writer};
use crate::forces::external::Inputs;
use crate::math::number_text;
use crate::outputs::Outputs;
use crate::scene::{ATOL_RANGE_M, Overrides, RTOL_RANGE, STEP_RANGE_S, SceneError};
use crate::series::vtk::Series;
use crate::sim::Simulation;
use crate::state::State;
use fmi2::log::{Category, Logger};
use fmi2::types::fmi2Status;
use fmi2::{FmiError, FmiResult, Info, Step, StepError, error};
use std::ffi::{CStr, CString};
use std::path::PathBuf;

/// The plant as the adapter sees it.
pub static INFO: Info<Slot> = Info {
    model_name: "tethernet",
    model_identifier: "tethernet",
    description: env!("CARGO_PKG_DESCRIPTION"),
    version: env!("CARGO_PKG_VERSION"),
    generation_tool: concat!(
        "tethernet ",
        env!("CARGO_PKG_VERSION"),
        " (examples/gen_model_description.rs)"
    ),
    table_source: "src/fmi/variables.rs",
    variables: VARIABLES,
    units: variables::UNITS,
    enumerations: variables::enumerations,
    default_experiment: (0.0, 10.0, 0.01),
    state_magic: b"TNETFMU\0",
    // 3: the adapter's framing and the plant's part split
    state_version: 5,
    html_sections,
};

/// The solver methods and the scenes shipped, for the HTML page.
fn html_sections() -> Vec<(String, Vec<String>)> {
    let methods = variables::solver_methods()
        .iter()
        .map(|(value, name, description)| format!("{value} = {name}: {description}"))
        .collect();
    let scenes = crate::scene::PRESETS
        .iter()
        .map(|(name, text)| {
            let description = crate::scene::parse(text, name)
                .map(|s| s.description)
                .unwrap_or_default();
            format!("{name}: {description}")
        })
        .collect();
    vec![
        ("solver.method".to_string(), methods),
        (
            "Scenes shipped (resources/scenes/*.toml, also built into the library)".to_string(),
            scenes,
        ),
    ]
}

/// Parameter values as the host set them (sentinels: 0 or -1 = the scene's).
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// `scene`: a preset name or a .toml path.
    pub scene: String,
    /// `scene.set`: assignments to scene keys (empty: none).
    pub scene_set: String,
    /// `output.vtk_dir`: where the ParaView series goes (empty: none).
    pub vtk_dir: String,
    /// `output.vtk_interval` \[s\] (0: every communication point).
    pub vtk_interval_s: f64,
    /// `SolverMethod` enumeration value, 1..=5.
    pub method: i32,
    /// `solver.rtol` (0: the scene's).
    pub rtol: f64,
    /// \[m\]
    pub atol_m: f64,
    /// \[s\]
    pub step_s: f64,
    /// \[Pa\]
    pub tether_youngs_pa: f64,
    /// `tether.damping_ratio` (-1: the scene's).
    pub tether_damping_ratio: f64,
    /// `tether.segments` (0: the scene's).
    pub tether_segments: i32,
    /// \[Pa\]
    pub net_youngs_pa: f64,
    /// `net.damping_ratio` (-1: the scene's).
    pub net_damping_ratio: f64,
}

impl Params {
    /// The start values of the variable table.
    pub fn start() -> Params {
        let mut p = Params {
            scene: String::new(),
            scene_set: String::new(),
            vtk_dir: String::new(),
            vtk_interval_s: 0.0,
            method: 0,
            rtol: 0.0,
            atol_m: 0.0,
            step_s: 0.0,
            tether_youngs_pa: 0.0,
            tether_damping_ratio: 0.0,
            tether_segments: 0,
            net_youngs_pa: 0.0,
            net_damping_ratio: 0.0,
        };
        for v in variables::VARIABLES {
            if let Slot::Param(slot) = v.slot {
                match v.start {
                    Start::Real(x) => *p.real_mut(slot).expect("real parameter") = x,
                    Start::Integer(i) => *p.int_mut(slot).expect("integer parameter") = i,
                    Start::String(s) => *p.string_mut(slot).expect("string parameter") = s.into(),
                    Start::None | Start::Boolean(_) => {
                        unreachable!("parameter {} without a start of its type", v.name)
                    }
                }
            }
        }
        p
    }

    fn real_mut(&mut self, p: Param) -> Option<&mut f64> {
        Some(match p {
            Param::Rtol => &mut self.rtol,
            Param::Atol => &mut self.atol_m,
            Param::Step => &mut self.step_s,
            Param::TetherYoungs => &mut self.tether_youngs_pa,
            Param::TetherDamping => &mut self.tether_damping_ratio,
            Param::NetYoungs => &mut self.net_youngs_pa,
            Param::NetDamping => &mut self.net_damping_ratio,
            Param::VtkInterval => &mut self.vtk_interval_s,
            _ => return None,
        })
    }

    fn real(&self, p: Param) -> Option<f64> {
        Some(match p {
            Param::Rtol => self.rtol,
            Param::Atol => self.atol_m,
            Param::Step => self.step_s,
            Param::TetherYoungs => self.tether_youngs_pa,
            Param::TetherDamping => self.tether_damping_ratio,
            Param::NetYoungs => self.net_youngs_pa,
            Param::NetDamping => self.net_damping_ratio,
            Param::VtkInterval => self.vtk_interval_s,
            _ => return None,
        })
    }

    fn string(&self, p: Param) -> Option<&str> {
        match p {
            Param::Scene => Some(&self.scene),
            Param::SceneSet => Some(&self.scene_set),
            Param::VtkDir => Some(&self.vtk_dir),
            _ => None,
        }
    }

    fn string_mut(&mut self, p: Param) -> Option<&mut String> {
        match p {
            Param::Scene => Some(&mut self.scene),
            Param::SceneSet => Some(&mut self.scene_set),
            Param::VtkDir => Some(&mut self.vtk_dir),
            _ => None,
        }
    }

    /// The String parameters as C strings, for `fmi2GetString`.
    fn c_strings(&self) -> Vec<(Param, CString)> {
        [Param::Scene, Param::SceneSet, Param::VtkDir]
            .into_iter()
            .map(|p| {
                let s = self.string(p).expect("string parameter");
                (p, CString::new(s).unwrap_or_default())
            })
            .collect()
    }

    fn int(&self, p: Param) -> Option<i32> {
        match p {
            Param::Method => Some(self.method),
            Param::TetherSegments => Some(self.tether_segments),
            _ => None,
        }
    }

    fn int_mut(&mut self, p: Param) -> Option<&mut i32> {
        match p {
            Param::Method => Some(&mut self.method),
            Param::TetherSegments => Some(&mut self.tether_segments),
            _ => None,
        }
    }

    /// Scene overrides: 0 (or -1 for damping ratios, 1 for the method) keeps the scene's value.
    pub fn overrides(&self) -> Result<Overrides, SceneError> {
        let pos = |x: f64| (x != 0.0).then_some(x);
        let xi = |x: f64| (x != -1.0).then_some(x);
        let method = variables::method_of(self.method).ok_or_else(|| {
            SceneError::value("solver.method", self.method, variables::methods_expected())
        })?;
        let segments = match self.tether_segments {
            0 => None,
            n if n > 0 => Some(n as usize),
            n => {
                return Err(SceneError::value(
                    "tether.segments",
                    n,
                    "must be >= 1 (0 keeps the scene's)",
                ));
            }
        };
        let sets = crate::scene::parse_assignments(&self.scene_set)?;
        Ok(Overrides {
            sets,
            method,
            rtol: pos(self.rtol),
            atol_m: pos(self.atol_m),
            step_s: pos(self.step_s),
            safety: None,
            tether_youngs_modulus_pa: pos(self.tether_youngs_pa),
            tether_damping_ratio: xi(self.tether_damping_ratio),
            tether_segments: segments,
            net_youngs_modulus_pa: pos(self.net_youngs_pa),
            net_damping_ratio: xi(self.net_damping_ratio),
        })
    }
}

/// Outputs cached at the last communication point.
#[derive(Debug, Clone)]
struct Snapshot {
    outputs: Outputs,
    rhs_evals: u64,
    factorizations: u64,
}

/// Closing winches in the model (one per bullet when the scene has a closing
/// ring); before the simulation is built, none are known.
fn winches_present(sim: Option<&Simulation>) -> usize {
    sim.map_or(0, |s| s.model().winches())
}

/// The inputs at their start values: every winch input present, at 0.
fn start_inputs() -> Inputs {
    Inputs {
        winch_reeled_m: vec![0.0; variables::WINCH_INPUTS],
        ..Default::default()
    }
}

/// The plant's part of an FMU state.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantState {
    /// The parameter values: the state is the whole instance, and an
    /// instance of other values takes them (and rebuilds) on restore.
    pub params: Params,
    /// Bit k: the absent-winch warning for winch k was given.
    pub winch_warned: u8,
    /// `None` before the simulation is built.
    pub state: Option<State>,
}

/// Parameters, inputs, the simulation once built, the output cache.
pub struct Plant {
    resource_dir: Option<PathBuf>,
    params: Params,
    /// The String parameters as returned by `fmi2GetString`.
    strings_c: Vec<(Param, CString)>,
    inputs: Inputs,
    sim: Option<Simulation>,
    cache: Option<Snapshot>,
    /// A warning was logged while applying inputs (a clamped winch): the
    /// step that applied them returns fmi2Warning.
    warned: bool,
    /// Bit k: the absent-winch warning for winch k was given.
    winch_warned: u8,
    /// The ParaView series of `output.vtk_dir`, opened by the first step.
    series: SeriesOut,
}

/// Where the ParaView series stands.
#[derive(Debug, Default)]
enum SeriesOut {
    /// Not opened yet (or no `output.vtk_dir`).
    #[default]
    Closed,
    /// Writing; the next frame is due at the first communication point at or after `next_s`.
    Open { series: Series, next_s: f64 },
    /// A write failed (warned once); no more frames.
    Stopped,
}

impl Plant {
    fn ensure_sim(&mut self, log: &Logger) -> Result<&mut Simulation, FmiError> {
        if self.sim.is_none() {
            let scene = &self.params.scene;
            let built = self
                .params
                .overrides()
                .and_then(|o| Simulation::from_source(scene, self.resource_dir.as_deref(), &o))
                .map_err(|e| error(format!("scene = \"{scene}\": cannot build it: {e}")))?;
            let winches = built.model().winches();
            if winches > variables::WINCH_INPUTS {
                return Err(error(format!(
                    "scene = \"{scene}\": cannot build it: its closing ring has {winches} winches (one per bullet), \
                     this FMU has inputs for {} (winch[1..{}].reeled)",
                    variables::WINCH_INPUTS,
                    variables::WINCH_INPUTS
                )));
            }
            self.sim = Some(built);
            self.cache = None;
        }
        let sim = self.sim.as_mut().expect("built above");
        sim.set_inputs(self.inputs.clone())
            .map_err(|e| error(e.message))?;
        // clamped winch commands: the core clamps, the host hears of it here
        for w in sim.take_warnings() {
            log.log(fmi2Status::Warning, Category::StatusWarning, &w);
            self.warned = true;
        }
        Ok(sim)
    }

    /// [`Plant::ensure_sim`] for a restored state: its inputs were set (and
    /// any clamp reported) when it was taken, so no warning is repeated.
    fn ensure_sim_quietly(&mut self) -> Result<&mut Simulation, FmiError> {
        self.ensure_sim(&Logger::silent())
    }

    /// Recompute the output cache (one force evaluation).
    fn refresh(&mut self) {
        if let Some(sim) = self.sim.as_mut() {
            let outputs = sim.outputs();
            self.cache = Some(Snapshot {
                outputs,
                rhs_evals: sim.state().work.rhs_evals,
                factorizations: sim.state().work.factorizations,
            });
        }
    }

    fn snapshot(&mut self, log: &Logger) -> Result<&Snapshot, FmiError> {
        if self.cache.is_none() {
            self.ensure_sim(log)?;
            self.refresh();
        }
        Ok(self.cache.as_ref().expect("refreshed"))
    }

    /// Warn once per winch that a nonzero command on a winch the scene does
    /// not have has no effect; `true` when it warned.
    /// A ParaView frame at host time `t_s` when `output.vtk_dir` asks for
    /// one now; a failure warns once and stops the series.
    fn record_frame(&mut self, t_s: f64, log: &Logger) {
        if self.params.vtk_dir.is_empty() || matches!(self.series, SeriesOut::Stopped) {
            return;
        }
        let interval = self.params.vtk_interval_s;
        let due = match &self.series {
            SeriesOut::Open { next_s, .. } => t_s >= *next_s - 1e-9 * next_s.abs().max(1.0),
            _ => true,
        };
        let Some(sim) = self.sim.as_mut().filter(|_| due) else {
            return;
        };
        let mut frame = sim.frame();
        frame.t_s = t_s;
        let written = match &mut self.series {
            SeriesOut::Open { series, .. } => series.write(&frame),
            _ => {
                Series::create(std::path::Path::new(&self.params.vtk_dir)).and_then(|mut series| {
                    series.write(&frame)?;
                    self.series = SeriesOut::Open {
                        series,
                        next_s: 0.0,
                    };
                    Ok(())
                })
            }
        };
        match (written, &mut self.series) {
            (Err(e), _) => {
                let msg = format!(
                    "output.vtk_dir = \"{}\": {e}; the ParaView series stops here, the simulation goes on",
                    self.params.vtk_dir
                );
                log.log(fmi2Status::Warning, Category::StatusWarning, &msg);
                self.warned = true;
                self.series = SeriesOut::Stopped;
            }
            (Ok(()), SeriesOut::Open { next_s, .. }) => {
                *next_s = if interval > 0.0 {
                    ((t_s / interval + 1e-9).floor() + 1.0) * interval
                } else {
                    t_s
                };
            }
            (Ok(()), _) => unreachable!("a written series is open"),
        }
    }

    fn warn_absent_winch(&mut self, k: usize, x: f64, log: &Logger) -> bool {
        let present = winches_present(self.sim.as_ref());
        if x == 0.0 || k < present || self.winch_warned & (1 << k) != 0 {
            return false;
        }
        self.winch_warned |= 1 << k;
        log.log(
            fmi2Status::Warning,
            Category::StatusWarning,
            &format!(
                "fmi2SetReal: winch[{}].reeled = {x}: this scene has {present} closing winches, the input has no effect (warned once)",
                k + 1
            ),
        );
        true
    }

    /// `solver.method` or `solver.step` changed with the simulation built:
    /// it switches integrator from its current state (1 and 0 meaning the
    /// scene's own); on failure `undo` restores the parameter.
    fn retune(&mut self, undo: impl FnOnce(&mut Params)) -> FmiResult {
        let resolved = self.solver_choice();
        let sim = self.sim.as_mut().expect("retune with the simulation built");
        match resolved.and_then(|(m, h)| sim.set_integrator(m, h).map_err(|e| error(e.message))) {
            Ok(()) => Ok(fmi2Status::OK),
            Err(e) => {
                undo(&mut self.params);
                Err(e)
            }
        }
    }

    /// The integrator and step `solver.method` and `solver.step` select:
    /// the scene's (with `scene.set`) where they keep it.
    fn solver_choice(&self) -> Result<(crate::scene::Method, Option<f64>), FmiError> {
        let p = &self.params;
        let method = variables::method_of(p.method).ok_or_else(|| {
            error(format!(
                "solver.method = {}: {}",
                p.method,
                variables::methods_expected()
            ))
        })?;
        let step_s = (p.step_s != 0.0).then_some(p.step_s);
        if let (Some(m), Some(h)) = (method, step_s) {
            return Ok((m, Some(h)));
        }
        let own = crate::scene::parse_assignments(&p.scene_set)
            .and_then(|sets| crate::scene::load_with(&p.scene, self.resource_dir.as_deref(), &sets))
            .map_err(|e| {
                error(format!(
                    "scene = \"{}\": cannot read its integrator: {e}",
                    p.scene
                ))
            })?
            .integrator;
        Ok((method.unwrap_or(own.method), step_s.or(own.step_s)))
    }

    /// A parameter changed: the simulation is rebuilt when next needed.
    fn invalidate(&mut self) {
        self.sim = None;
        self.cache = None;
        self.series = SeriesOut::Closed;
    }
}

impl fmi2::Model for Plant {
    type Slot = Slot;
    type State = PlantState;

    fn info() -> &'static Info<Slot> {
        &INFO
    }

    fn new(resource_dir: Option<PathBuf>) -> Self {
        let params = Params::start();
        Self {
            resource_dir,
            strings_c: params.c_strings(),
            params,
            inputs: start_inputs(),
            sim: None,
            cache: None,
            warned: false,
            winch_warned: 0,
            series: SeriesOut::Closed,
        }
    }

    fn reset(&mut self) {
        let params = Params::start();
        self.strings_c = params.c_strings();
        self.params = params;
        self.inputs = start_inputs();
        self.invalidate();
        self.winch_warned = 0;
    }

    /// Build the simulation from the parameters.
    fn initialize(&mut self, log: &Logger) -> Result<String, FmiError> {
        self.ensure_sim(log)?;
        for k in 0..self.inputs.winch_reeled_m.len() {
            self.warn_absent_winch(k, self.inputs.winch_reeled_m[k], log);
        }
        self.refresh();
        let m = self.sim.as_ref().expect("built").model();
        Ok(format!(
            "scene `{}` built: {} nodes, {} segments, {} bodies, integrator {}",
            m.name,
            m.n_nodes(),
            m.rigging.segments.len(),
            m.bodies.len(),
            m.integrator.method.name(),
        ))
    }

    fn get_real(&mut self, v: &Var, log: &Logger) -> Result<f64, FmiError> {
        Ok(match v.slot {
            Slot::Param(p) => self.params.real(p).expect("real parameter"),
            Slot::Input(i) => *input_mut(&mut self.inputs, i),
            Slot::Output(o) => output_real(&self.snapshot(log)?.outputs, o),
        })
    }

    fn get_integer(&mut self, v: &Var, log: &Logger) -> Result<i32, FmiError> {
        Ok(match v.slot {
            Slot::Param(p) => self.params.int(p).expect("integer parameter"),
            Slot::Output(Output::ContactCount) => self.snapshot(log)?.outputs.contact_count,
            Slot::Output(Output::RhsEvals) => {
                self.snapshot(log)?.rhs_evals.min(i32::MAX as u64) as i32
            }
            Slot::Output(Output::Factorizations) => {
                self.snapshot(log)?.factorizations.min(i32::MAX as u64) as i32
            }
            s => unreachable!("integer slot {s:?}"),
        })
    }

    fn get_boolean(&mut self, v: &Var, log: &Logger) -> Result<bool, FmiError> {
        match v.slot {
            Slot::Output(Output::ContactImpact) => Ok(self.snapshot(log)?.outputs.contact_impact),
            Slot::Output(Output::WinchStalled(k)) => {
                self.snapshot(log)?;
                Ok(self.sim.as_ref().is_some_and(|s| s.winch_stalled(k)))
            }
            s => unreachable!("boolean slot {s:?}"),
        }
    }

    fn get_string(&mut self, v: &Var) -> Result<&CStr, FmiError> {
        let found = self
            .strings_c
            .iter()
            .find(|(p, _)| Slot::Param(*p) == v.slot);
        Ok(&found.expect("string parameter").1)
    }

    fn set_real(&mut self, v: &Var, x: f64, log: &Logger) -> FmiResult {
        match v.slot {
            Slot::Param(p) => {
                let old = std::mem::replace(self.params.real_mut(p).expect("real parameter"), x);
                if p == Param::Step && self.sim.is_some() {
                    return self.retune(|q| q.step_s = old);
                }
                self.invalidate();
                Ok(fmi2Status::OK)
            }
            Slot::Input(i) => {
                *input_mut(&mut self.inputs, i) = x;
                // before the scene is built the winch count is unknown:
                // initialize checks the inputs then
                if let Input::Winch(k) = i
                    && self.sim.is_some()
                    && self.warn_absent_winch(k, x, log)
                {
                    return Ok(fmi2Status::Warning);
                }
                Ok(fmi2Status::OK)
            }
            Slot::Output(_) => unreachable!("the adapter refuses to set outputs"),
        }
    }

    /// The gaps the declared ranges cannot express: a sentinel or a value
    /// in the scene's range.
    fn check_real(&self, v: &Var, x: f64) -> Result<(), FmiError> {
        let Slot::Param(p) = v.slot else {
            return Ok(());
        };
        let (sentinel, lo, hi_open) = match p {
            // the scene's ranges; the declared max covers the upper ends
            Param::Rtol => (0.0, RTOL_RANGE.0, Some(RTOL_RANGE.1)),
            Param::Atol => (0.0, ATOL_RANGE_M.0, None),
            Param::Step => (0.0, STEP_RANGE_S.0, None),
            Param::TetherDamping | Param::NetDamping => (-1.0, 0.0, None),
            _ => return Ok(()),
        };
        let inside = x >= lo && hi_open.is_none_or(|hi| x < hi);
        if x == sentinel || inside {
            return Ok(());
        }
        let upper = hi_open.map_or(String::new(), |hi| format!(" and < {}", number_text(hi)));
        Err(error(format!(
            "{} = {}: expected {sentinel} (the scene's) or >= {}{upper}",
            v.name,
            number_text(x),
            number_text(lo)
        )))
    }

    fn set_integer(&mut self, v: &Var, x: i32, _log: &Logger) -> FmiResult {
        let Slot::Param(p) = v.slot else {
            unreachable!("only parameters are settable integers")
        };
        if p == Param::Method && variables::method_of(x).is_none() {
            return Err(error(format!(
                "{} = {x}: {}",
                v.name,
                variables::methods_expected()
            )));
        }
        let old = std::mem::replace(self.params.int_mut(p).expect("integer parameter"), x);
        if p == Param::Method && self.sim.is_some() {
            return self.retune(|q| q.method = old);
        }
        self.invalidate();
        Ok(fmi2Status::OK)
    }

    fn set_boolean(&mut self, v: &Var, _x: bool, _log: &Logger) -> FmiResult {
        unreachable!("no settable Boolean variable ({})", v.name)
    }

    fn set_string(&mut self, v: &Var, s: &str, _log: &Logger) -> FmiResult {
        if s.contains('\0') {
            return Err(error(format!("{} contains a NUL byte", v.name)));
        }
        let Slot::Param(p) = v.slot else {
            unreachable!("no settable String variable but parameters ({})", v.name)
        };
        *self.params.string_mut(p).expect("string parameter") = s.to_string();
        self.strings_c = self.params.c_strings();
        self.invalidate();
        Ok(fmi2Status::OK)
    }

    fn do_step(&mut self, step: &Step, log: &Logger) -> Result<fmi2Status, StepError> {
        let t_end = step.current_s + step.h_s;
        self.warned = false;
        self.ensure_sim(log).map_err(StepError::Refused)?;
        if matches!(self.series, SeriesOut::Closed) {
            self.record_frame(step.current_s, log);
        }
        let sim = self.sim.as_mut().expect("built above");
        let evals0 = sim.state().work.rhs_evals;
        if let Err(e) = sim.advance_to(t_end - step.t_start_s) {
            return Err(StepError::Failed(error(format!(
                "step from t = {} s by h = {} s failed {e}",
                step.current_s, step.h_s
            ))));
        }
        let (evals, steps) = (sim.state().work.rhs_evals - evals0, sim.state().work.steps);
        self.record_frame(t_end, log);
        self.refresh();
        log.log(
            fmi2Status::OK,
            Category::Solver,
            &format!("fmi2DoStep: t = {t_end} s, {evals} force evaluations this step, {steps} steps in total"),
        );
        Ok(if self.warned {
            fmi2Status::Warning
        } else {
            fmi2Status::OK
        })
    }

    fn save(&self) -> PlantState {
        PlantState {
            params: self.params.clone(),
            winch_warned: self.winch_warned,
            state: self.sim.as_ref().map(|s| s.state().clone()),
        }
    }

    /// The whole instance: a state of other parameter values brings them,
    /// and the simulation is rebuilt from them.
    fn restore(&mut self, st: &PlantState, _log: &Logger) -> FmiResult {
        if st.params != self.params {
            self.params = st.params.clone();
            self.strings_c = self.params.c_strings();
            self.invalidate();
        }
        match &st.state {
            Some(s) => {
                // the host's view: every winch input, whatever the state holds
                self.inputs = s.inputs.clone();
                self.inputs
                    .winch_reeled_m
                    .resize(variables::WINCH_INPUTS, 0.0);
                let sim = self.ensure_sim_quietly()?;
                sim.set_state(s.clone()).map_err(|e| error(e.message))?;
            }
            None => self.invalidate(),
        }
        self.winch_warned = st.winch_warned;
        self.refresh();
        Ok(fmi2Status::OK)
    }

    fn state_time_s(st: &PlantState) -> Option<f64> {
        st.state.as_ref().map(|s| s.t_s)
    }

    /// `params | winch warned u8 | has state u8 | State::encode`.
    fn encode(st: &PlantState) -> Vec<u8> {
        let mut w = Writer::default();
        put_params(&mut w, &st.params);
        w.put_u8(st.winch_warned);
        w.put_u8(st.state.is_some() as u8);
        if let Some(s) = &st.state {
            w.put_bytes(&s.encode());
        }
        w.bytes
    }

    fn decode(bytes: &[u8]) -> Result<PlantState, String> {
        let mut r = Reader::new(bytes, 0, "FMU state");
        let params = get_params(&mut r)?;
        params
            .overrides()
            .map_err(|e| format!("FMU state parameters: {e}"))?;
        let winch_warned = r.get_u8()?;
        let state = match r.get_u8()? {
            0 => {
                r.finish()?;
                None
            }
            1 => Some(decode_payload(r.take(r.remaining())?)?),
            v => return Err(format!("FMU state flag {v}, expected 0 or 1")),
        };
        Ok(PlantState {
            params,
            winch_warned,
            state,
        })
    }
}

/// `scene | scene.set | output.vtk_dir | method u32 | tether.segments u32 |
/// the Real parameters f64`, each string as `length u64 | UTF-8`.
fn put_params(w: &mut Writer, p: &Params) {
    for s in [&p.scene, &p.scene_set, &p.vtk_dir] {
        w.put_u64(s.len() as u64);
        w.put_bytes(s.as_bytes());
    }
    w.put_u32(p.method as u32);
    w.put_u32(p.tether_segments as u32);
    for x in [
        p.rtol,
        p.atol_m,
        p.step_s,
        p.tether_youngs_pa,
        p.tether_damping_ratio,
        p.net_youngs_pa,
        p.net_damping_ratio,
        p.vtk_interval_s,
    ] {
        w.put_f64(x);
    }
}

fn get_string(r: &mut Reader, name: &str) -> Result<String, String> {
    let n =
        usize::try_from(r.get_u64()?).map_err(|_| format!("FMU state: {name} length overflows"))?;
    String::from_utf8(r.take(n)?.to_vec()).map_err(|_| format!("FMU state: {name} is not UTF-8"))
}

fn get_params(r: &mut Reader) -> Result<Params, String> {
    let scene = get_string(r, "scene")?;
    let scene_set = get_string(r, "scene.set")?;
    let vtk_dir = get_string(r, "output.vtk_dir")?;
    let (method, tether_segments) = (r.get_u32()? as i32, r.get_u32()? as i32);
    let mut x = [0.0; 8];
    for v in &mut x {
        *v = r.get_f64()?;
    }
    let [
        rtol,
        atol_m,
        step_s,
        tether_youngs_pa,
        tether_damping_ratio,
        net_youngs_pa,
        net_damping_ratio,
        vtk_interval_s,
    ] = x;
    Ok(Params {
        scene,
        scene_set,
        vtk_dir,
        vtk_interval_s,
        method,
        rtol,
        atol_m,
        step_s,
        tether_youngs_pa,
        tether_damping_ratio,
        tether_segments,
        net_youngs_pa,
        net_damping_ratio,
    })
}

/// The state in a payload; its vector length is the payload's second word
/// (the simulation checks that it fits the model).
fn decode_payload(payload: &[u8]) -> Result<State, String> {
    let n_y = payload
        .get(8..16)
        .map(|s| u64::from_le_bytes(s.try_into().expect("8 bytes")) as usize)
        .ok_or("state payload truncated")?;
    State::decode(payload, n_y)
}

fn input_mut(i: &mut Inputs, slot: Input) -> &mut f64 {
    match slot {
        Input::Thrust => &mut i.thrust_n,
        Input::Rcs(k) => &mut i.rcs_force_body_n[k],
        Input::Torque(k) => &mut i.control_torque_body_n_m[k],
        Input::Winch(k) => &mut i.winch_reeled_m[k],
    }
}

fn output_real(o: &Outputs, slot: Output) -> f64 {
    let e = &o.energy;
    match slot {
        Output::TetherTension => o.tether_tension_n,
        Output::TetherTensionMax => o.tether_tension_max_n,
        Output::NetTensionMax => o.net_tension_max_n,
        Output::ClosingTensionMax => o.closing_tension_max_n,
        Output::TargetHTowAxial => o.target_h_tow_axial_n_m_s,
        Output::TargetHTowCross => o.target_h_tow_cross_n_m_s,
        Output::RelR(k) => o.rel_r_lvlh_m[k],
        Output::RelV(k) => o.rel_v_lvlh_m_s[k],
        Output::RelDistance => o.rel_distance_m,
        Output::ChaserR(k) => o.chaser_r_eci_m[k],
        Output::ChaserV(k) => o.chaser_v_eci_m_s[k],
        Output::ChaserQ(k) => o.chaser_q_eci_to_body[k],
        Output::ChaserOmega(k) => o.chaser_omega_body_rad_s[k],
        Output::TargetQ(k) => o.target_q_eci_to_body[k],
        Output::TargetOmega(k) => o.target_omega_body_rad_s[k],
        Output::TargetH(k) => o.target_h_body_n_m_s[k],
        Output::Bullet(b, k) => o.bullet_r_lvlh_m.get(b).map_or(0.0, |r| r[k]),
        Output::ContactForce(k) => o.contact_force_n[k],
        Output::ContactTorque(k) => o.contact_torque_n_m[k],
        Output::Energy(EnergyTerm::Kinetic) => e.kinetic_j,
        Output::Energy(EnergyTerm::Elastic) => e.elastic_j,
        Output::Energy(EnergyTerm::Potential) => e.potential_j,
        Output::Energy(EnergyTerm::Dissipated) => e.dissipated_j,
        Output::Energy(EnergyTerm::ExternalWork) => e.external_work_j,
        Output::Energy(EnergyTerm::EnvironmentWork) => e.environment_work_j,
        Output::ChaserMass => o.chaser_mass_kg,
        Output::ChaserPropellantUsed => o.chaser_propellant_used_kg,
        Output::Density => o.density_kg_m3,
        Output::Sunlight => o.sunlit,
        Output::BodyDistance => o.body_distance_m,
        Output::BodyContactForce => o.body_contact_force_n,
        Output::ChaserAltitude => o.chaser_altitude_m,
        Output::ChaserFlightPathAngle => o.chaser_flight_path_angle_rad,
        Output::SunDirection(k) => o.sun_direction_eci[k],
        Output::WinchActual(k) => o.winch_reeled_actual_m.get(k).copied().unwrap_or(0.0),
        Output::ContactCount
        | Output::ContactImpact
        | Output::RhsEvals
        | Output::Factorizations
        | Output::WinchStalled(_) => {
            unreachable!("not a Real output")
        }
    }
}
