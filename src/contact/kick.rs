//! Locally implicit contact after a verlet velocity kick: each contact of
//! the last evaluation trades its explicit normal-damping and friction
//! impulses for backward-Euler ones, so neither the contact damping nor a
//! tiny friction threshold bounds the step (docs/design.md, "Step bound"
//! and "Friction and the integrators"). The elastic part k_c x^1.5 stays
//! explicit: its stiffness is in the bound.

use super::friction;
use super::scratch::Record;
use crate::math::{Vec3, vec3_at};
use crate::model::{ContactModel, Masses, Model};
use crate::workspace::Workspace;

/// After a velocity kick of length `c` \[s\]: for each contact of the last
/// evaluation, replace the explicit contact impulse `c (f_n n + f_t)` by
/// the one with the normal damping and the friction backward Euler, give
/// the difference back to the body at the contact point, and correct the
/// dissipated-energy entry of `y`. Without hysteresis the normal impulse
/// stays the explicit one.
pub fn kick_contacts(
    model: &Model,
    masses: &Masses,
    cm: &ContactModel,
    ws: &Workspace,
    y: &mut [f64],
    c: f64,
) {
    if cm.mu <= 0.0 && cm.lambda <= 0.0 {
        return;
    }
    let lay = &model.layout;
    let n_nodes = model.n_nodes();
    // a point's velocity slot and mass: a bullet knot moves with its bullet's
    // centre of mass (translation only)
    let slot = |p: usize, y: &[f64]| {
        if p < n_nodes {
            (lay.node_v(p), masses.node_kg[p])
        } else {
            let ab = model.attachments[p - n_nodes].body;
            (lay.body_v(ab), model.body_mass(masses, y, ab).0)
        }
    };
    for rec in &ws.contact.records {
        if cm.lambda <= 0.0 && rec.f_n <= 0.0 {
            continue; // no normal impulse, so no friction either
        }
        let law = Implicit { rec, cm, c };
        let impulse = if rec.w_other == 0.0 {
            point_kick(&law, slot(rec.point as usize, y), y, lay.dissipated())
        } else {
            let ends = [slot(rec.point as usize, y), slot(rec.other as usize, y)];
            thread_kick(&law, ends, y, lay.dissipated())
        };
        // the body's explicit reaction was -c (f_n n + f_t): move it to -impulse
        react(model, masses, ws, y, rec, impulse - law.explicit());
    }
}

/// Give the body of contact `rec` the reaction -`dj_eci` \[N s\] of an extra
/// impulse its point received, at the contact point (linear and angular).
pub fn react(
    model: &Model,
    masses: &Masses,
    ws: &Workspace,
    y: &mut [f64],
    rec: &Record,
    dj_eci: Vec3,
) {
    let lay = &model.layout;
    let b = rec.body as usize;
    let props = model.body_props(masses, y, b);
    let ob = lay.body_v(b);
    let vb = vec3_at(y, ob) - dj_eci / props.mass_kg;
    y[ob..ob + 3].copy_from_slice(vb.as_slice());
    let ow = lay.body_w(b);
    let dw = props.inv_inertia_times(&rec.arm_body_m.cross(&(ws.body_c[b] * (-dj_eci))));
    let wb = vec3_at(y, ow) + dw;
    y[ow..ow + 3].copy_from_slice(wb.as_slice());
}

/// One contact's implicit kick of length `c` \[s\].
struct Implicit<'a> {
    rec: &'a Record,
    cm: &'a ContactModel,
    c: f64,
}

impl Implicit<'_> {
    /// The explicit impulse the kick gave the contact point \[N s\], taken
    /// back whole: [`Self::impulse`] gives the normal one back (as it was
    /// without hysteresis).
    fn explicit(&self) -> Vec3 {
        (self.rec.normal_eci * self.rec.f_n + self.rec.f_t_eci) * self.c
    }

    /// The implicit impulse on a contact point of effective mass `m` \[kg\]
    /// (`inv_m` = 1 / m) moving at `rel` \[m/s\] against the surface once
    /// the explicit impulse is taken back, and the dissipated-energy
    /// correction \[J\]. Reciprocals instead of divisions: at some 40
    /// contacts an evaluation the divider's throughput is what the kick costs.
    fn impulse(&self, rel: Vec3, (m, inv_m): (f64, f64)) -> (Vec3, f64) {
        let (rec, cm, c) = (self.rec, self.cm, self.c);
        let n = rec.normal_eci;
        let (j_n, de_n) = if cm.lambda > 0.0 {
            self.normal(-n.dot(&rel), inv_m)
        } else {
            (c * rec.f_n, 0.0)
        };
        if cm.mu <= 0.0 || j_n <= 0.0 {
            // no friction impulse: the explicit one's booked power goes too
            return (n * j_n, de_n - c * rec.p_friction_w);
        }
        let (j_t, de_t) = self.friction(rel - n * n.dot(&rel), (m, inv_m), j_n);
        (n * j_n + j_t, de_n + de_t)
    }

    /// Backward Euler in the damping of F_n = k_c x^1.5 + lambda x^1.5 x_dot
    /// (x at the evaluation, clamped F_n >= 0) from the approach rate
    /// `x_dot0` \[m/s\]: the impulse J = c F_n(x_dot1), x_dot1 = x_dot0 - J/m
    /// \[N s\], and the dissipated-energy correction: the non-elastic
    /// impulse's work at the mean rate, less the explicit power's.
    fn normal(&self, x_dot0: f64, inv_m: f64) -> (f64, f64) {
        let (rec, cm, c) = (self.rec, self.cm, self.c);
        let x15 = rec.depth_m * rec.depth_m.sqrt();
        let elastic = cm.k_c * x15;
        let damping = cm.lambda * x15;
        let j = (c * (elastic + damping * x_dot0) / (1.0 + c * damping * inv_m)).max(0.0);
        let x_dot1 = x_dot0 - j * inv_m;
        let de = (j - c * elastic) * 0.5 * (x_dot0 + x_dot1) - c * rec.p_normal_w;
        (j, de)
    }

    /// The backward-Euler friction impulse of a slip `s0` \[m/s\] under the
    /// normal impulse `j_n` \[N s\] of this kick, and the dissipated-energy
    /// correction.
    fn friction(&self, s0: Vec3, (m, inv_m): (f64, f64), j_n: f64) -> (Vec3, f64) {
        let (rec, cm, c) = (self.rec, self.cm, self.c);
        let sigma0 = s0.norm();
        let beta = cm.mu * j_n * inv_m;
        let sigma1 = friction::implicit_slip(sigma0, beta, cm.v_s_m_s);
        if sigma0 <= 0.0 {
            return (Vec3::zeros(), -c * rec.p_friction_w);
        }
        // |impulse| = m (sigma0 - sigma1): 0 <= sigma1 <= sigma0
        let loss = m * (sigma0 - sigma1);
        let impulse = s0 * (-loss / sigma0);
        (
            impulse,
            loss * 0.5 * (sigma0 + sigma1) - c * rec.p_friction_w,
        )
    }
}

/// A knot's contact: its velocity at slot `o` of mass `m` gets the implicit
/// impulse instead of the explicit one; returns the impulse.
fn point_kick(law: &Implicit, (o, m): (usize, f64), y: &mut [f64], dissipated: usize) -> Vec3 {
    let inv_m = 1.0 / m;
    let v_pre = vec3_at(y, o) - law.explicit() * inv_m;
    let (impulse, de) = law.impulse(v_pre - law.rec.v_surface_eci, (m, inv_m));
    let v1 = v_pre + impulse * inv_m;
    y[o..o + 3].copy_from_slice(v1.as_slice());
    y[dissipated] += de;
    impulse
}

/// A thread's contact: the point at t between its ends (slots and masses
/// `ends`) has the effective mass 1 / ((1 - t)^2 / m_i + t^2 / m_j); the
/// implicit impulse replaces the explicit one, shared by the same weights.
fn thread_kick(law: &Implicit, ends: [(usize, f64); 2], y: &mut [f64], dissipated: usize) -> Vec3 {
    let w = [1.0 - law.rec.w_other, law.rec.w_other];
    // each end's share of an impulse at the point, w_k / m_k
    let share = [0, 1].map(|k| w[k] / ends[k].1);
    let explicit = law.explicit();
    let v_pre = [0, 1].map(|k| vec3_at(y, ends[k].0) - explicit * share[k]);
    let inv_m = w[0] * share[0] + w[1] * share[1];
    let rel = w[0] * v_pre[0] + w[1] * v_pre[1] - law.rec.v_surface_eci;
    let (impulse, de) = law.impulse(rel, (1.0 / inv_m, inv_m));
    for k in 0..2 {
        let o = ends[k].0;
        let v1 = v_pre[k] + impulse * share[k];
        y[o..o + 3].copy_from_slice(v1.as_slice());
    }
    y[dissipated] += de;
    impulse
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::hunt_crossley::normal_force;

    const K_C: f64 = 500.0;
    const LAMBDA: f64 = 1.5 * 0.5 * K_C;

    fn contact_model() -> ContactModel {
        ContactModel {
            node_radius_m: 0.01,
            k_c: K_C,
            lambda: LAMBDA,
            alpha_s_m: 0.5,
            mu: 0.0,
            v_s_m_s: 1e-3,
            self_contact: false,
            shapes: Vec::new(),
            points: Vec::new(),
            threads: Vec::new(),
            threads_end_at_points: false,
            thickest_thread_m: 0.0,
            point_thread_start: Vec::new(),
            point_threads: Vec::new(),
        }
    }

    /// A knot's contact at `depth_m` evaluated at approach rate `x_dot_e`.
    fn record(depth_m: f64, x_dot_e: f64) -> Record {
        let (f_n, p_n) = normal_force(depth_m, x_dot_e, K_C, LAMBDA);
        Record {
            point: 0,
            other: 0,
            w_other: 0.0,
            body: 0,
            normal_eci: Vec3::z(),
            arm_body_m: Vec3::zeros(),
            depth_m,
            f_n,
            p_normal_w: p_n,
            f_t_eci: Vec3::zeros(),
            v_surface_eci: Vec3::zeros(),
            p_friction_w: 0.0,
        }
    }

    #[test]
    fn normal_impulse_is_the_backward_euler_root_and_books_its_work() {
        let cm = contact_model();
        let m = 1.2e-3;
        for depth in [1e-5, 1e-3, 2e-2] {
            for x_dot0 in [-2.0, -0.3, -1e-3, 0.0, 1e-3, 0.3, 2.0] {
                for c in [1e-6, 1e-4, 1e-2] {
                    let rec = record(depth, x_dot0);
                    let law = Implicit {
                        rec: &rec,
                        cm: &cm,
                        c,
                    };
                    let (j, de) = law.normal(x_dot0, 1.0 / m);
                    let x_dot1 = x_dot0 - j / m;
                    // the root of J = c F_n(x_dot1), clamp included
                    let (f1, _) = normal_force(depth, x_dot1, K_C, LAMBDA);
                    let scale = c * (K_C + LAMBDA * x_dot0.abs()) * depth.powf(1.5);
                    assert!(j >= 0.0, "J = {j}");
                    assert!(
                        (j - c * f1).abs() <= 1e-12 * scale,
                        "J {j} vs c F_n(x_dot1) {}",
                        c * f1
                    );
                    // booked: the kinetic energy the impulse removes less the
                    // elastic part's share, the explicit power taken back
                    let elastic = K_C * depth.powf(1.5);
                    let ke_loss = 0.5 * m * (x_dot0 * x_dot0 - x_dot1 * x_dot1);
                    let booked = de + c * rec.p_normal_w + c * elastic * 0.5 * (x_dot0 + x_dot1);
                    let ke = 0.5 * m * (x_dot0 * x_dot0 + x_dot1 * x_dot1);
                    assert!(
                        (booked - ke_loss).abs() <= 1e-12 * (ke + c * elastic * x_dot0.abs()),
                        "booked {booked} J, kinetic energy removed {ke_loss} J"
                    );
                }
            }
        }
    }

    #[test]
    fn short_kicks_give_the_explicit_impulse_and_damping_never_reverses_the_approach() {
        let cm = contact_model();
        let m = 1.2e-3;
        // consistency: J / c -> F_n(x_dot0) as c -> 0
        let rec = record(1e-3, 0.3);
        let law = Implicit {
            rec: &rec,
            cm: &cm,
            c: 1e-9,
        };
        let (j, _) = law.normal(0.3, 1.0 / m);
        assert!(
            (j / 1e-9 - rec.f_n).abs() < 1e-5 * rec.f_n,
            "{} vs {}",
            j / 1e-9,
            rec.f_n
        );
        // at a vanishing depth the elastic part is nil: however long the
        // kick, the damping alone stops the approach at most
        let rec = record(1e-12, 1.0);
        for c in [1e-4, 1.0, 1e4] {
            let law = Implicit {
                rec: &rec,
                cm: &cm,
                c,
            };
            let (j, _) = law.normal(1.0, 1.0 / m);
            assert!(1.0 - j / m >= 0.0, "c = {c}: x_dot1 = {}", 1.0 - j / m);
        }
    }
}
