//! Scene -> Model: validate every value once and compile flat arrays.
//!
//! Assumptions (documented here, stated again in the presets):
//! - segment mass rho A l0 is lumped half to each end; a half landing on an
//!   attachment point adds to that body's mass (its inertia is unchanged);
//! - a bullet holds its knot at the bullet's centre of mass;
//! - `damping_n_s_m` is the coefficient of every segment (SPEC 3: with a
//!   damping ratio, c = 2 xi sqrt(m_s k) = 2 xi sqrt(rho E) A does not
//!   depend on the discretisation either);
//! - LVLH velocities are as seen in the rotating LVLH frame; body rates are
//!   inertial, in body axes.
//!
//! Validation: every error is a [`SceneError`] `path = value: expectation`.
//! Every float is checked finite (TOML has `nan` and `inf`); counts are
//! capped (net 1000 cells a side, tether 100000 segments) so a hostile file
//! cannot exhaust memory; values derived from extreme inputs (k, c, lumped
//! masses, inertia inverses, the initial state) are checked finite too.
//! Building never panics.

use super::net::{planar, plane_axes};
use super::*;
use crate::contact::compound::{Compound, OrientedBox};
use crate::contact::hunt_crossley::{hertz_stiffness, lambda};
use crate::math::{Quat, quat_from_xyzw, v3};
use crate::orbit::{MU_EARTH, R_EARTH, Reference, elements_to_eci, lvlh_axes, lvlh_omega_lvlh};
use crate::scene::*;

type R<T> = Result<T, SceneError>;

fn finite(path: &str, v: f64) -> R<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(SceneError::value(path, v, "must be a finite number"))
    }
}

fn positive(path: &str, v: f64, unit: &str) -> R<f64> {
    finite(path, v)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(SceneError::value(
            path,
            v,
            format!("must be > 0 {unit}").trim_end().to_string(),
        ))
    }
}

fn non_negative(path: &str, v: f64, unit: &str) -> R<f64> {
    finite(path, v)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(SceneError::value(
            path,
            v,
            format!("must be >= 0 {unit}").trim_end().to_string(),
        ))
    }
}

fn finite3(path: &str, a: [f64; 3]) -> R<Vec3> {
    for (k, x) in a.iter().enumerate() {
        finite(&format!("{path}[{k}]"), *x)?;
    }
    Ok(v3(a))
}

fn unit3(path: &str, a: [f64; 3]) -> R<Vec3> {
    let v = finite3(path, a)?;
    v.try_normalize(1e-12)
        .ok_or_else(|| SceneError::value(path, format!("{a:?}"), "must be a non-zero direction"))
}

/// Largest net: cells a side (1001 x 1001 knots, about 2 million threads).
const MAX_NET_CELLS: usize = 1000;
/// Longest tether discretisation [segments].
const MAX_TETHER_SEGMENTS: usize = 100_000;

/// A validated inertia matrix and its inverse (both finite).
fn inertia(path: &str, i: &Inertia) -> R<(Mat3, Mat3)> {
    // as written in the scene: `[a, b, c]` or `[[..], [..], [..]]`
    let written = match i {
        Inertia::Diagonal(d) => format!("{d:?}"),
        Inertia::Full(m) => format!("{m:?}"),
    };
    let m = match i {
        Inertia::Diagonal(d) => Mat3::from_diagonal(&finite3(path, *d)?),
        Inertia::Full(rows) => {
            let mut m = Mat3::zeros();
            for (r, row) in rows.iter().enumerate() {
                for (c, x) in row.iter().enumerate() {
                    m[(r, c)] = finite(&format!("{path}[{r}][{c}]"), *x)?;
                }
            }
            m
        }
    };
    let scale = m.abs().max();
    if (m - m.transpose()).abs().max() > 1e-9 * scale {
        return Err(SceneError::value(
            path,
            written.clone(),
            "must be symmetric",
        ));
    }
    if m.cholesky().is_none() {
        return Err(SceneError::value(
            path,
            written.clone(),
            "must be positive definite",
        ));
    }
    // extreme magnitudes (1e-310, 1e300) pass Cholesky but have no finite inverse
    match m.try_inverse() {
        Some(inv) if inv.iter().all(|x| x.is_finite()) => Ok((m, inv)),
        _ => Err(SceneError::value(
            path,
            written.clone(),
            "has no finite inverse: moments out of the representable range",
        )),
    }
}

/// Axes in which scene vectors are given.
struct Frames {
    /// LVLH -> ECI rotation at t = 0 (identity without an orbit).
    lvlh_to_eci: Mat3,
    /// LVLH angular velocity in LVLH axes [rad/s].
    omega_lvlh: Vec3,
}

impl Frames {
    /// Offset position and velocity in ECI axes from a vector pair given in `frame`.
    fn to_eci(&self, frame: Frame, r: Vec3, v: Vec3) -> (Vec3, Vec3) {
        match frame {
            Frame::Eci => (r, v),
            Frame::Lvlh => (
                self.lvlh_to_eci * r,
                self.lvlh_to_eci * (v + self.omega_lvlh.cross(&r)),
            ),
        }
    }
    fn q_eci_to(&self, frame: Frame) -> Quat {
        match frame {
            Frame::Eci => Quat::identity(),
            Frame::Lvlh => Quat::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(
                self.lvlh_to_eci.transpose(),
            )),
        }
    }
}

/// Initial state of a body before it enters `y`.
struct BodyInit {
    r: Vec3,
    v: Vec3,
    q: Quat,
    w: Vec3,
}

/// A segment end before free nodes and attachments are numbered.
#[derive(Clone, Copy)]
enum Pt {
    Free {
        mass: f64,
        r: Vec3,
        v: Vec3,
        label: NodeLabel,
    },
    Attached {
        body: usize,
        p_body: Vec3,
    },
}

struct Builder {
    pts: Vec<Pt>,
    /// (end a, end b, l0, k, c, kind)
    segs: Vec<(usize, usize, f64, f64, f64, SegmentKind)>,
    bodies: Vec<Body>,
    inits: Vec<BodyInit>,
}

impl Builder {
    fn add_mass(&mut self, p: usize, dm: f64) {
        match &mut self.pts[p] {
            Pt::Free { mass, .. } => *mass += dm,
            Pt::Attached { body, .. } => self.bodies[*body].mass_kg += dm,
        }
    }

    /// Position and velocity of a provisional point (offsets, ECI axes).
    fn point_state(&self, p: usize) -> (Vec3, Vec3) {
        match self.pts[p] {
            Pt::Free { r, v, .. } => (r, v),
            Pt::Attached { body, p_body } => {
                let b = &self.inits[body];
                let ct = b.q.inverse();
                (b.r + ct * p_body, b.v + ct * b.w.cross(&p_body))
            }
        }
    }

    /// A thread of `l0` between two points, with the material's k and c; lumps its mass.
    fn thread(&mut self, a: usize, b: usize, l0: f64, d: f64, mat: &Material, kind: SegmentKind) {
        let area = std::f64::consts::PI * d * d / 4.0;
        let k = mat.youngs_modulus_pa * area / l0;
        let ms = mat.density_kg_m3 * area * l0;
        let c = match (mat.damping_ratio, mat.damping_n_s_m) {
            (Some(xi), _) => 2.0 * xi * (ms * k).sqrt(),
            (None, Some(c)) => c,
            (None, None) => 0.0,
        };
        self.add_mass(a, 0.5 * ms);
        self.add_mass(b, 0.5 * ms);
        self.segs.push((a, b, l0, k, c, kind));
    }
}

fn material(path: &str, m: &Material) -> R<()> {
    positive(
        &format!("{path}.youngs_modulus_pa"),
        m.youngs_modulus_pa,
        "Pa",
    )?;
    positive(&format!("{path}.density_kg_m3"), m.density_kg_m3, "kg/m^3")?;
    match (m.damping_ratio, m.damping_n_s_m) {
        (Some(_), Some(_)) => Err(SceneError::new(
            path,
            "give either damping_ratio or damping_n_s_m, not both",
        )),
        (Some(x), None) => non_negative(&format!("{path}.damping_ratio"), x, "").map(|_| ()),
        (None, Some(c)) => non_negative(&format!("{path}.damping_n_s_m"), c, "N s/m").map(|_| ()),
        (None, None) => Err(SceneError::new(
            path,
            "missing damping: give damping_ratio or damping_n_s_m",
        )),
    }
}

fn body(path: &str, spec: &BodySpec, role: BodyRole, frames: &Frames) -> R<(Body, BodyInit)> {
    let mass = positive(&format!("{path}.mass_kg"), spec.mass_kg, "kg")?;
    let (inertia_body, inv_inertia_body) =
        inertia(&format!("{path}.inertia_kg_m2"), &spec.inertia_kg_m2)?;
    for (k, s) in spec.size_m.iter().enumerate() {
        positive(&format!("{path}.size_m[{k}]"), *s, "m")?;
    }
    finite3(
        &format!("{path}.tether_point_body_m"),
        spec.tether_point_body_m,
    )?;
    let thrust_axis_body = match spec.thrust_axis_body {
        Some(a) => unit3(&format!("{path}.thrust_axis_body"), a)?,
        None => Vec3::z(),
    };
    let ini = &spec.initial;
    let r = finite3(&format!("{path}.initial.r_m"), ini.r_m)?;
    let v = finite3(&format!("{path}.initial.v_m_s"), ini.v_m_s)?;
    let qa = ini.q_frame_to_body;
    for (k, x) in qa.iter().enumerate() {
        finite(&format!("{path}.initial.q_frame_to_body[{k}]"), *x)?;
    }
    let qn = qa.iter().map(|x| x * x).sum::<f64>().sqrt();
    if (qn - 1.0).abs() > 1e-6 {
        return Err(SceneError::value(
            format!("{path}.initial.q_frame_to_body"),
            format!("{qa:?}"),
            format!("must be a unit quaternion [x, y, z, w] (norm is {qn})"),
        ));
    }
    let w = finite3(
        &format!("{path}.initial.omega_body_deg_s"),
        ini.omega_body_deg_s,
    )? * std::f64::consts::PI
        / 180.0;
    let (r, v) = frames.to_eci(ini.frame, r, v);
    let q = quat_from_xyzw(qa) * frames.q_eci_to(ini.frame);
    let b = Body {
        role,
        mass_kg: mass,
        inv_inertia_body,
        inertia_body,
        size_m: v3(spec.size_m),
        thrust_axis_body,
    };
    Ok((b, BodyInit { r, v, q, w }))
}

fn integrator(spec: &IntegratorSpec) -> R<IntegratorSettings> {
    // lower bounds keep a run finite: below them a step count or an error
    // norm means nothing in f64
    if let Some(h) = spec.step_s {
        let h = finite("integrator.step_s", h)?;
        if !(1e-9..=1e3).contains(&h) {
            return Err(SceneError::value(
                "integrator.step_s",
                h,
                "must be in [1e-9, 1000] s",
            ));
        }
    }
    let s = finite("integrator.safety", spec.safety)?;
    if !(1e-3..=1.0).contains(&s) {
        return Err(SceneError::value(
            "integrator.safety",
            s,
            "must be in [0.001, 1]",
        ));
    }
    let rtol = finite("integrator.rtol", spec.rtol)?;
    if !(1e-14..1.0).contains(&rtol) {
        return Err(SceneError::value(
            "integrator.rtol",
            rtol,
            "must be in [1e-14, 1)",
        ));
    }
    let atol = finite("integrator.atol_m", spec.atol_m)?;
    if !(1e-15..=1e6).contains(&atol) {
        return Err(SceneError::value(
            "integrator.atol_m",
            atol,
            "must be in [1e-15, 1e6] m",
        ));
    }
    if spec.fixed_step && spec.step_s.is_none() {
        return Err(SceneError::new(
            "integrator.fixed_step",
            "fixed_step = true needs integrator.step_s",
        ));
    }
    Ok(IntegratorSettings::from(spec))
}

fn orbit(spec: &OrbitSpec) -> R<(Vec3, Vec3)> {
    positive("orbit.recenter_distance_m", spec.recenter_distance_m, "m")?;
    match (&spec.elements, &spec.state_eci) {
        (Some(_), Some(_)) => Err(SceneError::new(
            "orbit",
            "give either elements or state_eci, not both",
        )),
        (None, None) => Err(SceneError::new("orbit", "missing elements or state_eci")),
        (Some(e), None) => {
            let a = positive("orbit.elements.a_m", e.a_m, "m")?;
            let ecc = finite("orbit.elements.e", e.e)?;
            if !(0.0..1.0).contains(&ecc) {
                return Err(SceneError::value(
                    "orbit.elements.e",
                    ecc,
                    "must be in [0, 1) (closed orbit)",
                ));
            }
            if a * (1.0 - ecc) <= R_EARTH {
                return Err(SceneError::value(
                    "orbit.elements.a_m",
                    a,
                    format!(
                        "perigee radius {} m is inside the Earth (R_E = {R_EARTH} m)",
                        a * (1.0 - ecc)
                    ),
                ));
            }
            let d = std::f64::consts::PI / 180.0;
            let ang = |p: &str, x: f64| finite(&format!("orbit.elements.{p}"), x).map(|x| x * d);
            Ok(elements_to_eci(
                a,
                ecc,
                ang("i_deg", e.i_deg)?,
                ang("raan_deg", e.raan_deg)?,
                ang("argp_deg", e.argp_deg)?,
                ang("nu_deg", e.nu_deg)?,
                MU_EARTH,
            ))
        }
        (None, Some(s)) => {
            let r = finite3("orbit.state_eci.r_m", s.r_m)?;
            let v = finite3("orbit.state_eci.v_m_s", s.v_m_s)?;
            if r.norm() <= R_EARTH {
                return Err(SceneError::value(
                    "orbit.state_eci.r_m",
                    format!("{:?}", s.r_m),
                    "must be outside the Earth",
                ));
            }
            let h = r.cross(&v).norm();
            if h == 0.0 {
                return Err(SceneError::value(
                    "orbit.state_eci.v_m_s",
                    format!("{:?}", s.v_m_s),
                    "must not be parallel to r_m",
                ));
            }
            // vis-viva: the reference orbit is propagated as an ellipse
            let energy = 0.5 * v.norm_squared() - MU_EARTH / r.norm();
            if energy.is_nan() || energy >= 0.0 {
                return Err(SceneError::value(
                    "orbit.state_eci.v_m_s",
                    format!("{:?}", s.v_m_s),
                    format!(
                        "gives an open orbit (speed >= escape speed {} m/s)",
                        (2.0 * MU_EARTH / r.norm()).sqrt()
                    ),
                ));
            }
            let a = -MU_EARTH / (2.0 * energy);
            let ecc = (1.0 - h * h / (MU_EARTH * a)).max(0.0).sqrt();
            let perigee = a * (1.0 - ecc);
            if perigee.is_nan() || perigee <= R_EARTH {
                return Err(SceneError::value(
                    "orbit.state_eci",
                    format!("r_m = {:?}, v_m_s = {:?}", s.r_m, s.v_m_s),
                    format!("perigee radius {perigee} m is inside the Earth (R_E = {R_EARTH} m)"),
                ));
            }
            Ok((r, v))
        }
    }
}

/// An effect as written in a scene, quoted.
fn effect_name(e: Effect) -> &'static str {
    match e {
        Effect::Gravity => "\"gravity\"",
        Effect::J2 => "\"j2\"",
        Effect::GravityGradient => "\"gravity_gradient\"",
        Effect::Contact => "\"contact\"",
        Effect::Friction => "\"friction\"",
    }
}

/// The closing ring before points are numbered.
struct RingPre {
    /// (bullet number, bullet body, provisional points from its knot to the next bullet's).
    spans: Vec<(usize, usize, Vec<usize>)>,
    mesh_m: f64,
    ea_n: f64,
    rho_a_kg_m: f64,
    c_n_s_m: f64,
    min_segment_m: f64,
}

/// Most closing winches (FMU inputs `winch[1..8].reeled`).
const MAX_WINCHES: usize = 8;

/// Validate `[net.closing]` and lay the ring along the planar net's
/// perimeter through the bullets' knots (`holder[knot]` = bullet number).
fn closing_ring(
    spec: &ClosingSpec,
    net_mat: &Material,
    mesh_m: f64,
    side: usize,
    holder: &[Option<usize>],
    bullet_bodies: &[usize],
    net_first: usize,
) -> R<RingPre> {
    let d = positive("net.closing.diameter_m", spec.diameter_m, "m")?;
    let mat = spec.material(net_mat);
    material("net.closing", &mat)?;
    let min_segment_m = match spec.min_segment_m {
        Some(l) => {
            let l = positive("net.closing.min_segment_m", l, "m")?;
            if l > mesh_m {
                return Err(SceneError::value(
                    "net.closing.min_segment_m",
                    l,
                    format!(
                        "must be <= net.mesh_m = {mesh_m} m (the ring starts at one segment per mesh)"
                    ),
                ));
            }
            l
        }
        None => 0.5 * mesh_m,
    };
    if bullet_bodies.is_empty() {
        return Err(SceneError::new(
            "net.closing",
            "the closing ring needs at least one [[bullet]] to hold a winch",
        ));
    }
    if bullet_bodies.len() > MAX_WINCHES {
        return Err(SceneError::value(
            "net.closing",
            format!("{} bullets", bullet_bodies.len()),
            format!(
                "every bullet holds a winch: at most {MAX_WINCHES} (FMU inputs winch[1..{MAX_WINCHES}])"
            ),
        ));
    }
    // perimeter knots in order: row 0, last column, last row back, first column back
    let n = side;
    let mut perimeter: Vec<usize> = (0..n).collect();
    perimeter.extend((1..n).map(|r| r * n + n - 1));
    perimeter.extend((0..n - 1).rev().map(|c| (n - 1) * n + c));
    perimeter.extend((1..n - 1).rev().map(|r| r * n));
    let on_ring: Vec<(usize, usize)> = perimeter
        .iter()
        .enumerate()
        .filter_map(|(pos, &knot)| holder[knot].map(|b| (pos, b)))
        .collect();
    if on_ring.len() != bullet_bodies.len() {
        let off = (0..bullet_bodies.len())
            .find(|b| !on_ring.iter().any(|(_, x)| x == b))
            .unwrap_or(0);
        return Err(SceneError::new(
            format!("bullet[{off}].node"),
            "is not on the net's perimeter: with [net.closing] every bullet holds a winch on the mouth",
        ));
    }
    let np = perimeter.len();
    let mut spans = vec![];
    for (i, &(pos, bullet)) in on_ring.iter().enumerate() {
        let next = on_ring[(i + 1) % on_ring.len()].0;
        let gaps = if next > pos {
            next - pos
        } else {
            next + np - pos
        };
        let pts = (0..=gaps)
            .map(|g| net_first + perimeter[(pos + g) % np])
            .collect();
        spans.push((bullet, bullet_bodies[bullet], pts));
    }
    spans.sort_by_key(|s| s.0);
    let area = std::f64::consts::PI * d * d / 4.0;
    let ea_n = mat.youngs_modulus_pa * area;
    let rho_a_kg_m = mat.density_kg_m3 * area;
    let c_n_s_m = match (mat.damping_ratio, mat.damping_n_s_m) {
        // c = 2 xi sqrt(m_s k) = 2 xi sqrt(rho E) A: no l0 in it
        (Some(xi), _) => 2.0 * xi * (rho_a_kg_m * ea_n).sqrt(),
        (None, Some(c)) => c,
        (None, None) => 0.0,
    };
    let ring_kg = rho_a_kg_m * np as f64 * mesh_m;
    if !(ring_kg.is_finite() && ring_kg > 0.0 && ea_n.is_finite() && c_n_s_m.is_finite()) {
        return Err(SceneError::new(
            "net.closing",
            format!(
                "ring mass {ring_kg} kg, E A = {ea_n} N, c = {c_n_s_m} N s/m: must be finite and > 0 \
                 (diameter, modulus or density out of range)"
            ),
        ));
    }
    Ok(RingPre {
        spans,
        mesh_m,
        ea_n,
        rho_a_kg_m,
        c_n_s_m,
        min_segment_m,
    })
}

/// A body's contact shape from its `box` entries (default: one box of `size_m`).
fn shape(path: &str, spec: &BodySpec) -> R<Compound> {
    if spec.boxes.is_empty() {
        return Ok(Compound::single(v3(spec.size_m)));
    }
    let mut boxes = vec![];
    for (k, b) in spec.boxes.iter().enumerate() {
        let p = format!("{path}.box[{k}]");
        for (a, x) in b.size_m.iter().enumerate() {
            positive(&format!("{p}.size_m[{a}]"), *x, "m")?;
        }
        let c = finite3(&format!("{p}.center_body_m"), b.center_body_m)?;
        let q = b.q_body_to_box;
        for (a, x) in q.iter().enumerate() {
            finite(&format!("{p}.q_body_to_box[{a}]"), *x)?;
        }
        let qn = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if (qn - 1.0).abs() > 1e-6 {
            return Err(SceneError::value(
                format!("{p}.q_body_to_box"),
                format!("{q:?}"),
                format!("must be a unit quaternion [x, y, z, w] (norm is {qn})"),
            ));
        }
        boxes.push(OrientedBox {
            center_body_m: c,
            c_body_to_box: quat_from_xyzw(q).to_rotation_matrix().into_inner(),
            half_m: 0.5 * v3(b.size_m),
        });
    }
    Ok(Compound::new(boxes))
}

/// The `[contact]` table, validated (shapes and points are filled by the caller).
fn contact(spec: &ContactSpec, effects: &Effects) -> R<ContactModel> {
    let r = positive("contact.node_radius_m", spec.node_radius_m, "m")?;
    let k_c = match (spec.stiffness_n_m1_5, &spec.hertz) {
        (Some(_), Some(_)) => {
            return Err(SceneError::new(
                "contact",
                "give either stiffness_n_m1_5 or hertz, not both",
            ));
        }
        (None, None) => {
            return Err(SceneError::new(
                "contact",
                "missing stiffness: give stiffness_n_m1_5 or a hertz table",
            ));
        }
        (Some(k), None) => positive("contact.stiffness_n_m1_5", k, "N/m^1.5")?,
        (None, Some(h)) => {
            let e1 = positive(
                "contact.hertz.node_youngs_modulus_pa",
                h.node_youngs_modulus_pa,
                "Pa",
            )?;
            let e2 = positive(
                "contact.hertz.body_youngs_modulus_pa",
                h.body_youngs_modulus_pa,
                "Pa",
            )?;
            for (p, nu) in [
                ("contact.hertz.node_poisson", h.node_poisson),
                ("contact.hertz.body_poisson", h.body_poisson),
            ] {
                if !(0.0..0.5).contains(&finite(p, nu)?) {
                    return Err(SceneError::value(p, nu, "must be in [0, 0.5)"));
                }
            }
            let k = hertz_stiffness(r, e1, h.node_poisson, e2, h.body_poisson);
            if !(k.is_finite() && k > 0.0) {
                return Err(SceneError::value(
                    "contact.hertz",
                    k,
                    "gives a non-finite contact stiffness: moduli out of range",
                ));
            }
            k
        }
    };
    let alpha = non_negative(
        "contact.hysteresis_alpha_s_m",
        spec.hysteresis_alpha_s_m,
        "s/m",
    )?;
    let mu = non_negative("contact.friction_mu", spec.friction_mu, "")?;
    let v_s = positive("contact.friction_v_s_m_s", spec.friction_v_s_m_s, "m/s")?;
    if effects.friction && mu == 0.0 {
        return Err(SceneError::value(
            "contact.friction_mu",
            mu,
            "must be > 0 with the \"friction\" effect",
        ));
    }
    if !effects.friction && mu > 0.0 {
        return Err(SceneError::value(
            "contact.friction_mu",
            mu,
            "needs \"friction\" in effects",
        ));
    }
    for (k, b) in spec.bodies.iter().enumerate() {
        if spec.bodies[..k].contains(b) {
            return Err(SceneError::value(
                format!("contact.bodies[{k}]"),
                format!("\"{b:?}\"").to_lowercase(),
                "listed twice",
            ));
        }
    }
    if spec.bodies.is_empty() && !spec.self_contact {
        return Err(SceneError::new(
            "contact.bodies",
            "no body collides and self_contact is off: nothing to contact",
        ));
    }
    Ok(ContactModel {
        node_radius_m: r,
        k_c,
        lambda: lambda(alpha, k_c),
        alpha_s_m: alpha,
        mu,
        v_s_m_s: v_s,
        self_contact: spec.self_contact,
        shapes: vec![],
        points: vec![],
    })
}

impl Model {
    /// Validate `scene` and compile it. Never panics on any input.
    pub fn build(scene: &Scene) -> R<(Model, Reference)> {
        let integrator = integrator(&scene.integrator)?;

        // reference orbit, effects, frames
        let orbit_state = scene.orbit.as_ref().map(orbit).transpose()?;
        let mut effects = Effects::default();
        for (k, e) in scene.effects.iter().enumerate() {
            if scene.effects[..k].contains(e) {
                return Err(SceneError::value(
                    format!("effects[{k}]"),
                    effect_name(*e),
                    "listed twice",
                ));
            }
            match e {
                Effect::Gravity => effects.gravity = true,
                Effect::J2 => effects.j2 = true,
                Effect::GravityGradient => effects.gravity_gradient = true,
                Effect::Contact => effects.contact = true,
                Effect::Friction => effects.friction = true,
            }
        }
        if effects.gravity && orbit_state.is_none() {
            return Err(SceneError::value(
                "effects",
                effect_name(Effect::Gravity),
                "needs an [orbit] table (free-space scenes have no gravity)",
            ));
        }
        if (effects.j2 || effects.gravity_gradient) && !effects.gravity {
            let e = if effects.j2 {
                Effect::J2
            } else {
                Effect::GravityGradient
            };
            return Err(SceneError::value(
                "effects",
                effect_name(e),
                "needs \"gravity\" in effects too",
            ));
        }
        if effects.friction && !effects.contact {
            return Err(SceneError::value(
                "effects",
                effect_name(Effect::Friction),
                "needs \"contact\" in effects too",
            ));
        }
        let mut contact_model = match (&scene.contact, effects.contact) {
            (Some(c), true) => Some(contact(c, &effects)?),
            (None, true) => {
                return Err(SceneError::value(
                    "effects",
                    effect_name(Effect::Contact),
                    "needs a [contact] table",
                ));
            }
            (Some(_), false) => {
                return Err(SceneError::new(
                    "contact",
                    "the [contact] table needs \"contact\" in effects",
                ));
            }
            (None, false) => None,
        };
        let frames = match orbit_state {
            Some((r, v)) => Frames {
                lvlh_to_eci: lvlh_axes(&r, &v).transpose(),
                omega_lvlh: lvlh_omega_lvlh(&r, &v),
            },
            None => Frames {
                lvlh_to_eci: Mat3::identity(),
                omega_lvlh: Vec3::zeros(),
            },
        };

        let mut bld = Builder {
            pts: vec![],
            segs: vec![],
            bodies: vec![],
            inits: vec![],
        };
        let mut roles = Roles::default();
        let mut body_tether_point = vec![];
        for (path, spec, role) in [
            ("chaser", &scene.chaser, BodyRole::Chaser),
            ("target", &scene.target, BodyRole::Target),
        ] {
            if let Some(spec) = spec {
                let (b, init) = body(path, spec, role, &frames)?;
                match role {
                    BodyRole::Chaser => roles.chaser = Some(bld.bodies.len()),
                    _ => roles.target = Some(bld.bodies.len()),
                }
                body_tether_point.push((bld.bodies.len(), v3(spec.tether_point_body_m)));
                bld.bodies.push(b);
                bld.inits.push(init);
            }
        }
        if let Some(cm) = &mut contact_model {
            let bodies = scene
                .contact
                .as_ref()
                .map(|c| c.bodies.clone())
                .unwrap_or_default();
            for (k, which) in bodies.iter().enumerate() {
                let (name, spec, index) = match which {
                    ContactBody::Target => ("target", &scene.target, roles.target),
                    ContactBody::Chaser => ("chaser", &scene.chaser, roles.chaser),
                };
                let (Some(spec), Some(b)) = (spec, index) else {
                    return Err(SceneError::value(
                        format!("contact.bodies[{k}]"),
                        format!("\"{name}\""),
                        format!("the scene has no [{name}]"),
                    ));
                };
                cm.shapes.push((b, shape(name, spec)?));
            }
        }
        for (name, spec) in [("chaser", &scene.chaser), ("target", &scene.target)] {
            if let Some(s) = spec
                && !s.boxes.is_empty()
                && !contact_model
                    .as_ref()
                    .is_some_and(|c| c.shapes.iter().any(|(b, _)| bld.bodies[*b].name() == name))
            {
                return Err(SceneError::new(
                    format!("{name}.box"),
                    format!(
                        "contact boxes need \"contact\" in effects and \"{name}\" in contact.bodies"
                    ),
                ));
            }
        }
        if let Some(t) = &scene.target
            && t.thrust_axis_body.is_some()
        {
            return Err(SceneError::new(
                "target.thrust_axis_body",
                "only the chaser has a thrust axis",
            ));
        }

        // net
        let net_first = bld.pts.len();
        let mut net_side = 0;
        let mut ring_pre: Option<RingPre> = None;
        if let Some(net) = &scene.net {
            let size = positive("net.size_m", net.size_m, "m")?;
            let mesh = positive("net.mesh_m", net.mesh_m, "m")?;
            let cells = size / mesh;
            if cells.is_nan() || cells > MAX_NET_CELLS as f64 + 0.5 {
                return Err(SceneError::value(
                    "net.mesh_m",
                    mesh,
                    format!(
                        "net.size_m / net.mesh_m = {cells} cells a side; at most {MAX_NET_CELLS}"
                    ),
                ));
            }
            let n_cells = cells.round();
            if (cells - n_cells).abs() > 1e-9 * cells
                || n_cells < 2.0
                || !(n_cells as usize).is_multiple_of(2)
            {
                return Err(SceneError::value(
                    "net.mesh_m",
                    mesh,
                    format!(
                        "net.size_m / net.mesh_m = {cells} must be an even integer >= 2 (the medians need a centre line)"
                    ),
                ));
            }
            let mat = net.material();
            material("net", &mat)?;
            let th = &net.threads;
            let d_per = positive(
                "net.threads.perimeter_diameter_m",
                th.perimeter_diameter_m,
                "m",
            )?;
            let d_med = positive("net.threads.median_diameter_m", th.median_diameter_m, "m")?;
            let d_oth = positive("net.threads.other_diameter_m", th.other_diameter_m, "m")?;
            let ini = &net.initial;
            let axis = unit3("net.initial.shoot_axis", ini.shoot_axis)?;
            let fold = finite("net.initial.fold_scale", ini.fold_scale)?;
            if !(fold > 0.0 && fold <= 1.0) {
                return Err(SceneError::value(
                    "net.initial.fold_scale",
                    fold,
                    "must be in (0, 1]",
                ));
            }
            let centre = finite3("net.initial.center_m", ini.center_m)?;
            let vel = finite3("net.initial.velocity_m_s", ini.velocity_m_s)?;
            let geo = match net.topology {
                Topology::Planar => planar(n_cells as usize + 1, mesh),
            };
            net_side = geo.side;
            let (e1, e2) = plane_axes(&axis);
            for (k, p) in geo.knots.iter().enumerate() {
                let r_frame = centre + fold * (p.x * e1 + p.y * e2 + p.z * axis);
                let (r, v) = frames.to_eci(ini.frame, r_frame, vel);
                let label = NodeLabel::Net((k / geo.side) as u32, (k % geo.side) as u32);
                bld.pts.push(Pt::Free {
                    mass: 0.0,
                    r,
                    v,
                    label,
                });
            }
            for &(a, b, kind) in &geo.threads {
                let d = match kind {
                    SegmentKind::NetPerimeter => d_per,
                    SegmentKind::NetMedian => d_med,
                    _ => d_oth,
                };
                bld.thread(net_first + a, net_first + b, mesh, d, &mat, kind);
            }
            let threads_kg: f64 = (net_first..bld.pts.len())
                .map(|p| match bld.pts[p] {
                    Pt::Free { mass, .. } => mass,
                    Pt::Attached { .. } => 0.0,
                })
                .sum();
            if let Some(total) = net.mass_kg {
                positive("net.mass_kg", total, "kg")?;
                if total < threads_kg {
                    return Err(SceneError::value(
                        "net.mass_kg",
                        total,
                        format!(
                            "must be >= the thread mass {threads_kg:.6} kg computed from density and diameters"
                        ),
                    ));
                }
                let knot = (total - threads_kg) / geo.knots.len() as f64;
                for p in net_first..bld.pts.len() {
                    bld.add_mass(p, knot);
                }
            }

            // bullets take over their knots
            let n_knots = geo.knots.len();
            // which bullet holds each knot: O(1) duplicate test for any bullet count
            let mut holder: Vec<Option<usize>> = vec![None; n_knots];
            for (k, bs) in scene.bullet.iter().enumerate() {
                let path = format!("bullet[{k}]");
                let mass = positive(&format!("{path}.mass_kg"), bs.mass_kg, "kg")?;
                let (ib, inv_ib) = inertia(&format!("{path}.inertia_kg_m2"), &bs.inertia_kg_m2)?;
                if bs.node >= n_knots {
                    return Err(SceneError::value(
                        format!("{path}.node"),
                        bs.node,
                        format!(
                            "net knot index out of range: the net has {n_knots} knots (0..={})",
                            n_knots - 1
                        ),
                    ));
                }
                if let Some(j) = holder[bs.node] {
                    return Err(SceneError::value(
                        format!("{path}.node"),
                        bs.node,
                        format!("knot already held by bullet[{j}]"),
                    ));
                }
                holder[bs.node] = Some(k);
                let speed = non_negative(&format!("{path}.speed_m_s"), bs.speed_m_s, "m/s")?;
                let div = finite(&format!("{path}.divergence_deg"), bs.divergence_deg)?;
                if !(0.0..90.0).contains(&div) {
                    return Err(SceneError::value(
                        format!("{path}.divergence_deg"),
                        div,
                        "must be in [0, 90) deg",
                    ));
                }
                let p = net_first + bs.node;
                let Pt::Free {
                    mass: knot_mass, ..
                } = bld.pts[p]
                else {
                    return Err(SceneError::value(
                        format!("{path}.node"),
                        bs.node,
                        "knot already attached",
                    ));
                };
                let local = geo.knots[bs.node];
                let out = (local.x * e1 + local.y * e2)
                    .try_normalize(1e-12)
                    .unwrap_or(Vec3::zeros());
                let dv_frame =
                    speed * (div.to_radians().cos() * axis + div.to_radians().sin() * out);
                let r_frame = centre + fold * (local.x * e1 + local.y * e2);
                let (r, v) = frames.to_eci(ini.frame, r_frame, vel + dv_frame);
                let bi = bld.bodies.len();
                roles.bullets.push(bi);
                bld.bodies.push(Body {
                    role: BodyRole::Bullet(k as u32),
                    mass_kg: mass + knot_mass,
                    inv_inertia_body: inv_ib,
                    inertia_body: ib,
                    size_m: Vec3::zeros(),
                    thrust_axis_body: Vec3::z(),
                });
                bld.inits.push(BodyInit {
                    r,
                    v,
                    q: frames.q_eci_to(ini.frame),
                    w: Vec3::zeros(),
                });
                bld.pts[p] = Pt::Attached {
                    body: bi,
                    p_body: Vec3::zeros(),
                };
            }
            if let Some(spec) = &net.closing {
                ring_pre = Some(closing_ring(
                    spec,
                    &mat,
                    mesh,
                    geo.side,
                    &holder,
                    &roles.bullets,
                    net_first,
                )?);
            }
        } else if !scene.bullet.is_empty() {
            return Err(SceneError::new(
                "bullet",
                "bullets hold net knots, but the scene has no [net]",
            ));
        }
        let net_segments = 0..bld.segs.len();

        // tether
        let mut tether_segments = net_segments.end..net_segments.end;
        if let Some(t) = &scene.tether {
            let len = positive("tether.length_m", t.length_m, "m")?;
            let d = positive("tether.diameter_m", t.diameter_m, "m")?;
            if t.segments == 0 || t.segments > MAX_TETHER_SEGMENTS {
                return Err(SceneError::value(
                    "tether.segments",
                    t.segments,
                    format!("must be in 1..={MAX_TETHER_SEGMENTS}"),
                ));
            }
            let mat = t.material();
            material("tether", &mat)?;
            if t.from == t.to {
                return Err(SceneError::value(
                    "tether.to",
                    format!("\"{:?}\"", t.to).to_lowercase(),
                    "must differ from tether.from",
                ));
            }
            let end = |which: &str, e: TetherEnd, b: &mut Builder| -> R<usize> {
                let want = |role: Option<usize>, name: &str| {
                    role.ok_or_else(|| {
                        SceneError::value(
                            format!("tether.{which}"),
                            format!("\"{name}\""),
                            format!("the scene has no [{name}]"),
                        )
                    })
                };
                match e {
                    TetherEnd::Net => {
                        if net_side == 0 {
                            return Err(SceneError::value(
                                format!("tether.{which}"),
                                "\"net\"",
                                "the scene has no [net]",
                            ));
                        }
                        Ok(net_first + (net_side / 2) * net_side + net_side / 2)
                    }
                    TetherEnd::Chaser | TetherEnd::Target => {
                        let (name, bi) = if e == TetherEnd::Chaser {
                            ("chaser", want(roles.chaser, "chaser")?)
                        } else {
                            ("target", want(roles.target, "target")?)
                        };
                        let _ = name;
                        let p_body = body_tether_point
                            .iter()
                            .find(|(i, _)| *i == bi)
                            .map(|(_, p)| *p)
                            .unwrap_or_default();
                        b.pts.push(Pt::Attached { body: bi, p_body });
                        Ok(b.pts.len() - 1)
                    }
                }
            };
            let a = end("from", t.from, &mut bld)?;
            let b = end("to", t.to, &mut bld)?;
            let (ra, va) = bld.point_state(a);
            let (rb, vb) = bld.point_state(b);
            let span = (rb - ra).norm();
            if span > len * (1.0 + 1e-9) {
                return Err(SceneError::value(
                    "tether.length_m",
                    len,
                    format!(
                        "the tether ends start {span} m apart: the tether must not start stretched"
                    ),
                ));
            }
            let n = t.segments;
            let l0 = len / n as f64;
            let mut prev = a;
            let start = bld.segs.len();
            for k in 1..=n {
                let next = if k == n {
                    b
                } else {
                    let s = k as f64 / n as f64;
                    bld.pts.push(Pt::Free {
                        mass: 0.0,
                        r: ra + (rb - ra) * s,
                        v: va + (vb - va) * s,
                        label: NodeLabel::Tether(k as u32),
                    });
                    bld.pts.len() - 1
                };
                bld.thread(prev, next, l0, d, &mat, SegmentKind::Tether);
                prev = next;
            }
            tether_segments = start..bld.segs.len();
        }

        // closing ring: segments now, masses once the model exists (closing::configure)
        let mut closing_segments = bld.segs.len()..bld.segs.len();
        if let Some(pre) = &ring_pre {
            for (_, _, pts) in &pre.spans {
                for w in pts.windows(2) {
                    let (l0, k) = (pre.mesh_m, pre.ea_n / pre.mesh_m);
                    bld.segs
                        .push((w[0], w[1], l0, k, pre.c_n_s_m, SegmentKind::Closing));
                }
            }
            closing_segments.end = bld.segs.len();
        }

        // number free nodes first, then attachments
        let mut index = vec![0u32; bld.pts.len()];
        let mut nodes = Nodes::default();
        let mut node_state = vec![];
        for (p, pt) in bld.pts.iter().enumerate() {
            if let Pt::Free { mass, r, v, label } = *pt {
                if !(mass > 0.0 && mass.is_finite()) {
                    let (part, what) = match label {
                        NodeLabel::Tether(k) => ("tether", format!("bead {k}")),
                        NodeLabel::Net(r, c) => ("net", format!("knot ({r}, {c})")),
                    };
                    return Err(SceneError::value(
                        part,
                        what,
                        format!(
                            "lumped mass {mass} kg must be finite and > 0: density and diameter out of range"
                        ),
                    ));
                }
                index[p] = nodes.mass_kg.len() as u32;
                nodes.mass_kg.push(mass);
                nodes.inv_mass.push(1.0 / mass);
                nodes.label.push(label);
                node_state.push((r, v));
            }
        }
        let n_nodes = nodes.mass_kg.len();
        let mut attachments = vec![];
        for (p, pt) in bld.pts.iter().enumerate() {
            if let Pt::Attached { body, p_body } = *pt {
                index[p] = (n_nodes + attachments.len()) as u32;
                attachments.push(Attachment {
                    body,
                    p_body_m: p_body,
                });
            }
        }
        // derived values overflow or underflow for extreme inputs that each passed alone
        for (s, &(_, _, l0, k, c, kind)) in bld.segs.iter().enumerate() {
            if !(l0 > 0.0 && l0.is_finite() && k > 0.0 && k.is_finite() && c.is_finite()) {
                let (part, first) = match kind {
                    SegmentKind::Tether => ("tether", tether_segments.start),
                    SegmentKind::Closing => ("net.closing", closing_segments.start),
                    _ => ("net", 0),
                };
                return Err(SceneError::new(
                    part,
                    format!(
                        "segment {} gets l0 = {l0} m, k = {k} N/m, c = {c} N s/m: must be finite and > 0 \
                         (length, diameter, modulus or density out of range)",
                        s - first
                    ),
                ));
            }
        }
        for b in &bld.bodies {
            if !(b.mass_kg.is_finite()) {
                let path = match b.role {
                    BodyRole::Chaser => "chaser.mass_kg".to_string(),
                    BodyRole::Target => "target.mass_kg".to_string(),
                    BodyRole::Bullet(k) => format!("bullet[{k}].mass_kg"),
                };
                return Err(SceneError::value(
                    path,
                    b.mass_kg,
                    "must be finite after lumping thread mass",
                ));
            }
        }
        let mut segments = Segments::default();
        for &(a, b, l0, k, c, kind) in &bld.segs {
            segments.i.push(index[a]);
            segments.j.push(index[b]);
            segments.l0_m.push(l0);
            segments.k_n_m.push(k);
            segments.c_n_s_m.push(c);
            segments.kind.push(kind);
        }
        roles.net = net_segments;
        roles.tether = tether_segments;
        roles.closing = closing_segments.clone();
        roles.net_side = net_side;
        roles.net_points = (0..net_side * net_side)
            .map(|k| index[net_first + k])
            .collect();

        if bld.bodies.is_empty() && n_nodes == 0 {
            return Err(SceneError::new(
                "scene",
                "nothing to simulate: no body, tether or net",
            ));
        }

        let mut stages = vec![];
        if effects.gravity {
            stages.push(Stage::Gravity);
        }
        if effects.j2 {
            stages.push(Stage::J2);
        }
        if effects.gravity_gradient && !bld.bodies.is_empty() {
            stages.push(Stage::GravityGradient);
        }
        if roles.chaser.is_some() {
            stages.push(Stage::ChaserInputs);
        }
        if let Some(cm) = &mut contact_model {
            // free nodes, then bullet knots (bullets are small: their knot is the contact sphere)
            cm.points = (0..n_nodes as u32).collect();
            for (a, att) in attachments.iter().enumerate() {
                if matches!(bld.bodies[att.body].role, BodyRole::Bullet(_)) {
                    cm.points.push((n_nodes + a) as u32);
                }
            }
            stages.push(Stage::Contact);
        }

        let layout = Layout::new(n_nodes, bld.bodies.len());
        let mut y0 = vec![0.0; layout.len()];
        for (i, (r, v)) in node_state.iter().enumerate() {
            y0[layout.node_r(i)..layout.node_r(i) + 3].copy_from_slice(r.as_slice());
            y0[layout.node_v(i)..layout.node_v(i) + 3].copy_from_slice(v.as_slice());
        }
        for (b, init) in bld.inits.iter().enumerate() {
            y0[layout.body_r(b)..layout.body_r(b) + 3].copy_from_slice(init.r.as_slice());
            y0[layout.body_v(b)..layout.body_v(b) + 3].copy_from_slice(init.v.as_slice());
            let q = crate::math::quat_to_xyzw(&init.q);
            y0[layout.body_q(b)..layout.body_q(b) + 4].copy_from_slice(&q);
            y0[layout.body_w(b)..layout.body_w(b) + 3].copy_from_slice(init.w.as_slice());
        }

        if let Some(i) = y0.iter().position(|x| !x.is_finite()) {
            return Err(SceneError::value(
                "scene",
                format!("initial state entry {i} = {}", y0[i]),
                "positions or velocities too large to represent",
            ));
        }

        let orbit_model = match (orbit_state, &scene.orbit) {
            (Some((r, v)), Some(spec)) => Some(OrbitModel {
                r0_eci_m: r,
                v0_eci_m_s: v,
                mu_m3_s2: MU_EARTH,
                recenter_distance_m: spec.recenter_distance_m,
            }),
            _ => None,
        };
        let reference = match orbit_model {
            Some(o) => Reference {
                t_anchor_s: 0.0,
                r_eci_m: o.r0_eci_m,
                v_eci_m_s: o.v0_eci_m_s,
                mu_m3_s2: if effects.gravity { o.mu_m3_s2 } else { 0.0 },
            },
            None => Reference {
                t_anchor_s: 0.0,
                r_eci_m: Vec3::zeros(),
                v_eci_m_s: Vec3::zeros(),
                mu_m3_s2: 0.0,
            },
        };
        let model = Model {
            name: scene.name.clone(),
            nodes,
            attachments,
            segments,
            bodies: bld.bodies,
            roles,
            orbit: orbit_model,
            effects,
            stages,
            contact: contact_model,
            integrator,
            layout,
            y0,
            closing: None,
        };
        let mut model = model;
        if let Some(pre) = ring_pre {
            let spans: Vec<crate::closing::Span> = pre
                .spans
                .iter()
                .scan(closing_segments.start, |next, (bullet, body, pts)| {
                    let m = pts.len() - 1;
                    let segs = *next..*next + m;
                    *next += m;
                    Some(crate::closing::Span {
                        winch_body: *body,
                        bullet: *bullet,
                        points: pts.iter().map(|&p| index[p]).collect(),
                        segments: segs,
                        length_m: m as f64 * pre.mesh_m,
                    })
                })
                .collect();
            let mut particles: Vec<usize> = spans
                .iter()
                .flat_map(|s| s.points.iter())
                .map(|&p| {
                    let p = p as usize;
                    if p < n_nodes {
                        p
                    } else {
                        n_nodes + model.attachments[p - n_nodes].body
                    }
                })
                .collect();
            particles.sort_unstable();
            particles.dedup();
            let base_mass_kg = particles
                .iter()
                .map(|&q| {
                    if q < n_nodes {
                        model.nodes.mass_kg[q]
                    } else {
                        model.bodies[q - n_nodes].mass_kg
                    }
                })
                .collect();
            let n_spans = spans.len();
            model.closing = Some(crate::closing::ClosingRing {
                spans,
                ea_n: pre.ea_n,
                rho_a_kg_m: pre.rho_a_kg_m,
                c_n_s_m: pre.c_n_s_m,
                min_segment_m: pre.min_segment_m,
                particles,
                base_mass_kg,
            });
            crate::closing::configure(&mut model, &vec![0.0; n_spans]);
        }
        Ok((model, reference))
    }
}
