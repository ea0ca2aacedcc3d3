//! Vector types, named once, and the quaternion convention.
//!
//! Quaternions are stored scalar-last `[x, y, z, w]` (nalgebra's storage
//! order) and rotate ECI (or the scene's inertial axes) to BODY:
//! `v_body = q_eci_to_body * v_eci` (i.e. `q v q*`).

/// A 3-vector of f64 (positions \[m\], velocities [m/s], forces \[N\], ...).
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3 x 3 matrix of f64 (rotations, inertia [kg m^2], Jacobian blocks).
pub type Mat3 = nalgebra::Matrix3<f64>;
/// A unit quaternion, scalar-last storage, rotating ECI to body.
pub type Quat = nalgebra::UnitQuaternion<f64>;

/// `[x, y, z]` array to vector.
#[inline]
pub fn v3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// Scalar-last `[x, y, z, w]` to a unit quaternion (normalised).
pub fn quat_from_xyzw(q: [f64; 4]) -> Quat {
    Quat::from_quaternion(nalgebra::Quaternion::new(q[3], q[0], q[1], q[2]))
}

/// Unit quaternion to scalar-last `[x, y, z, w]`.
pub fn quat_to_xyzw(q: &Quat) -> [f64; 4] {
    let c = q.quaternion().coords;
    [c[0], c[1], c[2], c[3]]
}

/// Time derivative of `q_eci_to_body` (scalar-last components) for body
/// rates `omega_body` [rad/s]: with `p = q*` (body to ECI), `p_dot = p (x) w / 2`,
/// hence `q_dot = -w (x) q / 2` with `w = (omega_body, 0)`.
#[inline]
pub fn quat_dot_xyzw(q: [f64; 4], w: Vec3) -> [f64; 4] {
    let [x, y, z, s] = q;
    // -(1/2) (w, 0) (x) (v, s) = -(1/2) (s w + w x v, -w.v)
    let cx = w.y * z - w.z * y;
    let cy = w.z * x - w.x * z;
    let cz = w.x * y - w.y * x;
    [
        -0.5 * (s * w.x + cx),
        -0.5 * (s * w.y + cy),
        -0.5 * (s * w.z + cz),
        0.5 * (w.x * x + w.y * y + w.z * z),
    ]
}

/// Exact rotation of `q_eci_to_body` by constant body rates `omega_body` over `dt` \[s\].
pub fn quat_advance(q: &Quat, omega_body: Vec3, dt: f64) -> Quat {
    // body turns by +omega dt, so ECI->BODY composes with the inverse turn
    let turn = Quat::from_scaled_axis(-omega_body * dt);
    turn * q
}

/// The 3-vector stored at `y[o..o + 3]`.
#[inline]
pub fn vec3_at(y: &[f64], o: usize) -> Vec3 {
    Vec3::new(y[o], y[o + 1], y[o + 2])
}

/// Position and velocity of a point fixed at `p_body` on a body at
/// (`r`, `v`) turning at `omega_body`, with `c_body_to_eci` its attitude.
#[inline]
pub fn body_point(
    r: Vec3,
    v: Vec3,
    c_body_to_eci: &Mat3,
    omega_body: Vec3,
    p_body: &Vec3,
) -> (Vec3, Vec3) {
    (
        r + c_body_to_eci * p_body,
        v + c_body_to_eci * omega_body.cross(p_body),
    )
}

/// Rotation matrix ECI -> body from the scalar-last quaternion at `y[o..o+4]`
/// (normalised on the fly: RK stages are not unit).
#[inline]
pub fn rotation_from(y: &[f64], o: usize) -> Mat3 {
    let q = nalgebra::Quaternion::new(y[o + 3], y[o], y[o + 1], y[o + 2]);
    nalgebra::UnitQuaternion::from_quaternion(q)
        .to_rotation_matrix()
        .into_inner()
}

/// Store `v` at `y[o..o + 3]`.
#[inline]
pub fn put3(y: &mut [f64], o: usize, v: Vec3) {
    y[o] = v.x;
    y[o + 1] = v.y;
    y[o + 2] = v.z;
}

/// `x` as text: plain where that is short, else in exponent form
/// (`0.25`, `1e-9`, `3.2e17`); both forms read back to the same f64.
pub fn number_text(x: f64) -> String {
    if x == 0.0 || (1e-4..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
