//! Values a host sweeps, applied on top of a scene before it is compiled.

use super::{Assignment, Method, Scene, SceneError};

/// Optional replacements of scene values (all `None` by default). Validation
/// happens when the scene is compiled, so an override gets the same messages.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// Integrator scheme.
    pub method: Option<Method>,
    /// [-]
    pub rtol: Option<f64>,
    /// \[m\]
    pub atol_m: Option<f64>,
    /// \[s\]
    pub step_s: Option<f64>,
    /// Verlet fraction of its stability bound [-].
    pub safety: Option<f64>,
    /// Tether Young's modulus \[Pa\].
    pub tether_youngs_modulus_pa: Option<f64>,
    /// Tether damping ratio of its first axial mode \[-\] (replaces any other damping key).
    pub tether_damping_ratio: Option<f64>,
    /// Tether segment count.
    pub tether_segments: Option<usize>,
    /// Net Young's modulus \[Pa\].
    pub net_youngs_modulus_pa: Option<f64>,
    /// Net damping ratio [-].
    pub net_damping_ratio: Option<f64>,
    /// Assignments to any scene key, applied to the TOML before the scene
    /// is read (`--set`, `scene.set`); the fields above apply after them.
    pub sets: Vec<Assignment>,
}

impl Overrides {
    /// Apply to `scene`; an override of an absent part is an error naming it.
    pub fn apply(&self, scene: &mut Scene) -> Result<(), SceneError> {
        let it = &mut scene.integrator;
        if let Some(m) = self.method {
            it.method = m;
        }
        if let Some(v) = self.rtol {
            it.rtol = v;
        }
        if let Some(v) = self.atol_m {
            it.atol_m = v;
        }
        if let Some(v) = self.step_s {
            it.step_s = Some(v);
        }
        if let Some(v) = self.safety {
            it.safety = v;
        }
        let wants_tether = self.tether_youngs_modulus_pa.is_some()
            || self.tether_damping_ratio.is_some()
            || self.tether_segments.is_some();
        match scene.tether.as_mut() {
            Some(t) => {
                if let Some(v) = self.tether_youngs_modulus_pa {
                    t.youngs_modulus_pa = v;
                }
                if let Some(v) = self.tether_damping_ratio {
                    t.damping_ratio = Some(v);
                    t.damping_n_s_m = None;
                    t.segment_damping_ratio = None;
                    t.segment_damping_n_s_m = None;
                }
                if let Some(v) = self.tether_segments {
                    t.segments = v;
                }
            }
            None if wants_tether => {
                return Err(SceneError::new(
                    "tether",
                    format!("scene `{}` has no tether to override", scene.name),
                ));
            }
            None => {}
        }
        let wants_net = self.net_youngs_modulus_pa.is_some() || self.net_damping_ratio.is_some();
        match scene.net.as_mut() {
            Some(n) => {
                if let Some(v) = self.net_youngs_modulus_pa {
                    n.youngs_modulus_pa = v;
                }
                if let Some(v) = self.net_damping_ratio {
                    n.damping_ratio = Some(v);
                    n.damping_n_s_m = None;
                }
            }
            None if wants_net => {
                return Err(SceneError::new(
                    "net",
                    format!("scene `{}` has no net to override", scene.name),
                ));
            }
            None => {}
        }
        Ok(())
    }
}
