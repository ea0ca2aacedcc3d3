//! Narrow phase sphere vs box (face, edge, corner, inside), compounds, and
//! the slip velocity on a rotating box, against hand-computed values.

use tethernet::contact::box_point::{Feature, sphere_box};
use tethernet::contact::compound::{Compound, OrientedBox};
use tethernet::math::{Mat3, Vec3};
use tethernet::scene;
use tethernet::sim::Simulation;

fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).norm() < 1e-12
}

#[test]
fn face_contact_has_the_face_normal_and_depth() {
    let h = Vec3::new(1.0, 2.0, 3.0);
    let c = sphere_box(&Vec3::new(0.3, -0.5, 3.04), 0.05, &h).unwrap();
    assert_eq!(c.feature, Feature::Face);
    assert!(close(c.normal, Vec3::z()));
    assert!((c.depth_m - 0.01).abs() < 1e-12);
    assert!(close(c.point_m, Vec3::new(0.3, -0.5, 3.0)));
    let c = sphere_box(&Vec3::new(-1.02, 0.0, 0.0), 0.05, &h).unwrap();
    assert!(close(c.normal, -Vec3::x()));
    assert!((c.depth_m - 0.03).abs() < 1e-12);
    assert!(sphere_box(&Vec3::new(0.0, 2.06, 0.0), 0.05, &h).is_none());
}

#[test]
fn edge_contact_normal_points_from_the_edge() {
    let h = Vec3::new(1.0, 1.0, 1.0);
    let d = 0.03 / 2f64.sqrt();
    let c = sphere_box(&Vec3::new(1.0 + d, 0.2, 1.0 + d), 0.05, &h).unwrap();
    assert_eq!(c.feature, Feature::Edge);
    let s = 1.0 / 2f64.sqrt();
    assert!(close(c.normal, Vec3::new(s, 0.0, s)));
    assert!((c.depth_m - 0.02).abs() < 1e-12);
    assert!(close(c.point_m, Vec3::new(1.0, 0.2, 1.0)));
    // outside the sphere's reach of the edge, though within reach of both face planes
    let d = 0.04;
    assert!(sphere_box(&Vec3::new(1.0 + d, 0.0, 1.0 + d), 0.05, &h).is_none());
}

#[test]
fn corner_contact_normal_is_the_diagonal() {
    let h = Vec3::new(0.5, 0.5, 0.5);
    let d = 0.02 / 3f64.sqrt();
    let c = sphere_box(&Vec3::new(-0.5 - d, 0.5 + d, -0.5 - d), 0.05, &h).unwrap();
    assert_eq!(c.feature, Feature::Corner);
    let s = 1.0 / 3f64.sqrt();
    assert!(close(c.normal, Vec3::new(-s, s, -s)));
    assert!((c.depth_m - 0.03).abs() < 1e-12);
}

#[test]
fn centre_inside_pushes_out_through_the_nearest_face() {
    let h = Vec3::new(1.0, 1.0, 1.0);
    let c = sphere_box(&Vec3::new(0.2, -0.9, 0.1), 0.05, &h).unwrap();
    assert_eq!(c.feature, Feature::Inside);
    assert!(close(c.normal, -Vec3::y()));
    assert!((c.depth_m - 0.15).abs() < 1e-12);
    // depth is continuous through the surface: just outside vs just inside
    let out = sphere_box(&Vec3::new(0.0, 1.0 + 1e-9, 0.0), 0.05, &h).unwrap();
    let ins = sphere_box(&Vec3::new(0.0, 1.0 - 1e-9, 0.0), 0.05, &h).unwrap();
    assert!((out.depth_m - ins.depth_m).abs() < 3e-9 && close(out.normal, ins.normal));
}

#[test]
fn compound_panel_rotated_and_offset_gives_body_axes_contact() {
    // bus 1 m cube, panel 2 x 0.02 x 1 m at +y, turned 90 deg about z (its x along body y)
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let q = tethernet::math::quat_from_xyzw([0.0, 0.0, s, s]);
    let panel = OrientedBox {
        center_body_m: Vec3::new(0.0, 1.5, 0.0),
        c_body_to_box: q.to_rotation_matrix().into_inner().transpose(),
        half_m: Vec3::new(1.0, 0.01, 0.5),
    };
    let bus = OrientedBox {
        center_body_m: Vec3::zeros(),
        c_body_to_box: Mat3::identity(),
        half_m: Vec3::new(0.5, 0.5, 0.5),
    };
    let comp = Compound::new(vec![bus, panel]);
    assert!(comp.bound_radius_m >= 1.5 + 1.0);
    // node just off the panel's broad side (body +x), 1.8 m out along y
    let mut got = vec![];
    comp.contacts(&Vec3::new(0.01 + 0.04, 1.8, 0.0), 0.05, |c| got.push(c));
    assert_eq!(got.len(), 1);
    assert_eq!(got[0].box_index, 1);
    assert!((got[0].normal_body - Vec3::x()).norm() < 1e-12);
    assert!((got[0].depth_m - 0.01).abs() < 1e-12);
    assert!((got[0].point_body_m - Vec3::new(0.01, 1.8, 0.0)).norm() < 1e-12);
}

/// Free space: a heavy 1 m cube spinning about z at `w_deg_s`, one bead
/// (of a slack tether from a far chaser) at rest on the top face at x = rho.
#[test]
fn rotating_box_gives_slip_and_torque_of_the_surface_velocity() {
    let (k_c, r, mu, depth, rho, w_deg) = (1e4, 0.01, 0.3, 1e-3, 0.2, 10.0);
    let toml = format!(
        r#"
name = "spin-slip"
effects = ["contact", "friction"]
[contact]
node_radius_m = {r}
stiffness_n_m1_5 = {k_c}
hysteresis_alpha_s_m = 0.2
friction_mu = {mu}
friction_v_s_m_s = 1e-4
[chaser]
mass_kg = 1e9
inertia_kg_m2 = [1e9, 1e9, 1e9]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
frame = "eci"
r_m = [0.0, 0.0, 20.0]
[target]
mass_kg = 1e9
inertia_kg_m2 = [1e9, 1e9, 1e9]
size_m = [1.0, 1.0, 1.0]
[target.initial]
frame = "eci"
omega_body_deg_s = [0.0, 0.0, {w_deg}]
[tether]
length_m = 100.0
segments = 2
diameter_m = 0.001
youngs_modulus_pa = 1e9
density_kg_m3 = 1000.0
damping_n_s_m = 0.0
"#
    );
    let mut s = Simulation::new(&scene::parse(&toml, "t").unwrap()).unwrap();
    let lay = s.model().layout;
    let mut st = s.state().clone();
    let z = 0.5 + r - depth;
    st.y[lay.node_r(0)..lay.node_r(0) + 3].copy_from_slice(&[rho, 0.0, z]);
    st.y[lay.node_v(0)..lay.node_v(0) + 3].fill(0.0);
    s.set_state(st).unwrap();
    let o = s.outputs();
    // body point under the node (rho, 0, z) moves at w x a = w rho y; the node is at rest,
    // so it slips along -y (w rho >> v_s) and friction on it is +mu F_n y
    let f_n = k_c * depth.powf(1.5);
    let f_target = Vec3::new(0.0, -mu * f_n, -f_n);
    // the reaction acts on the node's line of action (through its centre),
    // which keeps angular momentum exact (src/contact/stage.rs)
    let tau = Vec3::new(rho, 0.0, z).cross(&f_target);
    let got_f = Vec3::from(o.contact_force_n);
    let got_tau = Vec3::from(o.contact_torque_n_m);
    assert_eq!(o.contact_count, 1);
    assert!(
        (got_f - f_target).norm() < 1e-9 * f_n,
        "force {got_f:?} vs {f_target:?}"
    );
    assert!(
        (got_tau - tau).norm() < 1e-9 * f_n,
        "torque {got_tau:?} vs {tau:?}"
    );
}
