//! The environment models against published truth: NRLMSISE-00's own check
//! table, and the anchors of the atmosphere at their place and time.

use tethernet::environment::atmosphere::Msis;
use tethernet::math::Vec3;
use tethernet::orbit::geodetic;
use tethernet::orbit::time::Epoch;

/// The NRLMSISE-00 distribution's test output (DOCUMENTATION, section 7,
/// C release 2007): cases varying one input from day 172, 29000 s UT,
/// 400 km, 60 N, 70 W, 16 h local solar time, F10.7 = F10.7A = 150, Ap = 4.
/// (day, UT s, altitude km, lat deg, lon deg, LST h, F10.7A, F10.7, Ap,
/// total mass g/cm^3, exospheric K, local K), 7 significant digits.
type Case = (i32, f64, f64, f64, f64, f64, f64, f64, f64, f64, f64, f64);

#[rustfmt::skip]
const CASES: [Case; 15] = [
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 4.074714e-15, 1.250540e3, 1.241416e3),
    (81, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 5.001846e-15, 1.166754e3, 1.161710e3),
    (172, 75000.0, 1000.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 2.756772e-18, 1.239892e3, 1.239891e3),
    (172, 29000.0, 100.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 3.584426e-10, 1.027318e3, 2.068878e2),
    (172, 29000.0, 400.0, 0.0, -70.0, 16.0, 150.0, 150.0, 4.0, 4.809630e-15, 1.212396e3, 1.208135e3),
    (172, 29000.0, 400.0, 60.0, 0.0, 16.0, 150.0, 150.0, 4.0, 4.355866e-15, 1.220146e3, 1.212712e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 4.0, 150.0, 150.0, 4.0, 2.470651e-15, 1.116385e3, 1.112999e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 70.0, 150.0, 4.0, 1.571889e-15, 1.031247e3, 1.024848e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 180.0, 4.0, 4.564420e-15, 1.306052e3, 1.293374e3),
    (172, 29000.0, 400.0, 60.0, -70.0, 16.0, 150.0, 150.0, 40.0, 4.974543e-15, 1.361868e3, 1.347389e3),
    (172, 29000.0, 0.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.261066e-3, 1.027318e3, 2.814648e2),
    (172, 29000.0, 10.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 4.059139e-4, 1.027318e3, 2.274180e2),
    (172, 29000.0, 30.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.950822e-5, 1.027318e3, 2.374389e2),
    (172, 29000.0, 50.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.294709e-6, 1.027318e3, 2.795551e2),
    (172, 29000.0, 70.0, 60.0, -70.0, 16.0, 150.0, 150.0, 4.0, 1.147668e-7, 1.027318e3, 2.190732e2),
];

/// Half a unit in the 7th significant digit, relative.
const PRINTED: f64 = 5.5e-7;

#[test]
fn nrlmsise00_reproduces_its_published_check_table() {
    let model = nrlmsise00::Model::new();
    for (k, c) in CASES.iter().enumerate() {
        let input = nrlmsise00::Input {
            day_of_year: c.0,
            seconds_of_day: c.1,
            altitude_km: c.2,
            latitude_deg: c.3,
            longitude_deg: c.4,
            local_solar_time_h: c.5,
            f107_average: c.6,
            f107: c.7,
            magnetic: nrlmsise00::MagneticActivity::Daily { ap: c.8 },
        };
        // the table's total is gtd7's (anomalous oxygen left out), in g/cm^3
        let out = model.gtd7(&input);
        let rho_g_cm3 = out.total_mass * 1e-3;
        for (what, got, want) in [
            ("density", rho_g_cm3, c.9),
            ("exospheric temperature", out.exospheric_temperature, c.10),
            ("temperature", out.temperature, c.11),
        ] {
            assert!(
                (got / want - 1.0).abs() < PRINTED,
                "case {k}: {what} {got:e}, published {want:e}"
            );
        }
    }
}

#[test]
fn an_anchor_reads_the_model_at_its_own_place_and_time() {
    // a point 400 km over 35 N, 20 E (geodetic) at 2022-03-20 15:33 UTC + 600 s:
    // the ECI position turns the Earth-fixed one by the Earth rotation angle
    let epoch = Epoch::parse("2022-03-20T15:33:00Z").unwrap();
    let msis = Msis::new(epoch, 120.0, 135.0, 12.0);
    let t = 600.0;
    let (lat, lon, h) = (35f64.to_radians(), 20f64.to_radians(), 400e3);
    let r_ecef = geodetic::position(lat, lon, h);
    let era = epoch.earth_rotation_angle(t);
    let r_eci = Vec3::new(
        era.cos() * r_ecef.x - era.sin() * r_ecef.y,
        era.sin() * r_ecef.x + era.cos() * r_ecef.y,
        r_ecef.z,
    );
    let anchor = msis.anchor(t, &r_eci);
    // day 79 of 2022, 15:43 UTC, local solar time 15:43 + 20 deg / 15
    let input = nrlmsise00::Input {
        day_of_year: 79,
        seconds_of_day: 15.0 * 3600.0 + 43.0 * 60.0,
        altitude_km: 400.0,
        latitude_deg: 35.0,
        longitude_deg: 20.0,
        local_solar_time_h: 15.0 + 43.0 / 60.0 + 20.0 / 15.0,
        f107_average: 135.0,
        f107: 120.0,
        magnetic: nrlmsise00::MagneticActivity::Daily { ap: 12.0 },
    };
    let want = nrlmsise00::Model::new().gtd7d(&input).total_mass;
    assert!((anchor.h_m - h).abs() < 1e-6, "{}", anchor.h_m);
    assert!(
        (anchor.ln_rho.exp() / want - 1.0).abs() < 1e-9,
        "{:e} vs {want:e}",
        anchor.ln_rho.exp()
    );
}

/// A 1 m cube of `mass_kg` in a circular equatorial orbit at `h_m`, turning
/// with the orbit so one face meets the flow, under gravity and drag.
fn cube_in_orbit(h_m: f64, mass_kg: f64, extra_effects: &str, extra: &str) -> String {
    let a = tethernet::orbit::R_EARTH + h_m;
    let n_deg_s = (tethernet::orbit::MU_EARTH / (a * a * a))
        .sqrt()
        .to_degrees();
    format!(
        r#"
name = "cube"
effects = ["gravity", "drag"{extra_effects}]
[orbit]
epoch = "2022-03-20T15:33:00Z"
[orbit.elements]
a_m = {a}
[chaser]
mass_kg = {mass_kg}
inertia_kg_m2 = [{i}, {i}, {i}]
size_m = [1.0, 1.0, 1.0]
[chaser.initial]
omega_body_deg_s = [0.0, 0.0, {w}]
[integrator]
method = "dopri5"
rtol = 1e-10
atol_m = 1e-9
{extra}
"#,
        i = mass_kg / 6.0,
        w = -n_deg_s
    )
}

/// Osculating semi-major axis of the chaser [m].
fn semi_major_axis(sim: &mut tethernet::sim::Simulation) -> f64 {
    let o = sim.outputs();
    let r = Vec3::from(o.chaser_r_eci_m);
    let v = Vec3::from(o.chaser_v_eci_m_s);
    -tethernet::orbit::MU_EARTH
        / (2.0 * (0.5 * v.norm_squared() - tethernet::orbit::MU_EARTH / r.norm()))
}

#[test]
fn a_cube_decays_per_orbit_as_king_hele_predicts() {
    // King-Hele (Theory of Satellite Orbits in an Atmosphere, 1964):
    // da / rev = -2 pi F (c_d A / m) rho a^2 for a circular orbit, with the
    // co-rotating atmosphere's F = (1 - r omega_E cos i / v)^2
    let (h, m, cd, area) = (300e3, 100.0, 2.2, 1.0);
    let text = cube_in_orbit(h, m, "", "");
    let mut sim =
        tethernet::sim::Simulation::new(&tethernet::scene::parse(&text, "cube").unwrap()).unwrap();
    let a0 = semi_major_axis(&mut sim);
    let period = std::f64::consts::TAU * (a0.powi(3) / tethernet::orbit::MU_EARTH).sqrt();
    let steps = 100;
    for k in 1..=steps {
        sim.advance_to(period * k as f64 / steps as f64).unwrap();
    }
    let da = semi_major_axis(&mut sim) - a0;
    let v = (tethernet::orbit::MU_EARTH / a0).sqrt();
    let f = (1.0 - a0 * tethernet::orbit::OMEGA_EARTH / v).powi(2);
    let rho = tethernet::environment::atmosphere::exponential_density(h);
    let king_hele = -std::f64::consts::TAU * f * (cd * area / m) * rho * a0 * a0;
    eprintln!("da over one orbit {da:.3} m, King-Hele {king_hele:.3} m");
    assert!(
        (da / king_hele - 1.0).abs() < 0.02,
        "{da} m vs {king_hele} m"
    );
}

/// A slack straight tether of `length_m` in `segments` from the chaser (at
/// the reference point) along unit `dir` (ECI axes), everything moving with
/// the reference, in a circular equatorial orbit at `h_m`; drag alone on.
fn tether_scene(h_m: f64, length_m: f64, segments: usize, dir: [f64; 3], law: &str) -> String {
    let a = tethernet::orbit::R_EARTH + h_m;
    let end: Vec<f64> = dir.iter().map(|d| d * length_m).collect();
    format!(
        r#"
name = "tether-drag"
effects = ["drag"]
[drag]
thread_law = "{law}"
cd_bodies = 0.0
[orbit.elements]
a_m = {a}
[chaser]
mass_kg = 100.0
inertia_kg_m2 = [10.0, 10.0, 10.0]
size_m = [0.1, 0.1, 0.1]
[chaser.initial]
frame = "eci"
[target]
mass_kg = 100.0
inertia_kg_m2 = [10.0, 10.0, 10.0]
size_m = [0.1, 0.1, 0.1]
[target.initial]
frame = "eci"
r_m = [{}, {}, {}]
[tether]
length_m = {}
segments = {segments}
diameter_m = 0.003
youngs_modulus_pa = 25e9
density_kg_m3 = 1390.0
damping_n_s_m = 0.0
"#,
        end[0],
        end[1],
        end[2],
        length_m * (1.0 + 1e-9)
    )
}

/// Drag on every point of `text`'s scene at t = 0 [N] and the points' offsets [m].
fn thread_drag(text: &str) -> (Vec<Vec3>, Vec<Vec3>) {
    use tethernet::forces::external::Inputs;
    let scene = tethernet::scene::parse(text, "tether-drag").unwrap();
    let (model, reference) = tethernet::model::Model::build(&scene).unwrap();
    let mut ws = tethernet::workspace::Workspace::for_model(&model);
    let mut dy = vec![0.0; model.layout.len()];
    let inputs = Inputs::default();
    let mut d = tethernet::step::Dynamics {
        model: &model,
        rigging: &model.rigging,
        inputs: &inputs,
        reference: &reference,
        ws: &mut ws,
        evals: 0,
    };
    d.rhs(0.0, &model.y0, &mut dy);
    assert!(ws.tension.iter().all(|&t| t == 0.0), "the tether is slack");
    (ws.f.clone(), ws.r.clone())
}

/// The flow the scene's points meet: the reference velocity less the
/// co-rotating atmosphere at the reference [m/s] (the same at every point
/// to 1e-5 for offsets under a few km).
fn flow(h_m: f64) -> Vec3 {
    let a = tethernet::orbit::R_EARTH + h_m;
    let v = (tethernet::orbit::MU_EARTH / a).sqrt();
    Vec3::new(0.0, v - tethernet::orbit::OMEGA_EARTH * a, 0.0)
}

#[test]
fn a_tether_across_the_flow_feels_the_cylinder_drag_and_along_it_none() {
    let (h, l, d, cd) = (400e3, 100.0, 0.003, 1.2);
    let rho = tethernet::environment::atmosphere::exponential_density(h);
    let v = flow(h);
    let cylinder = 0.5 * rho * v.norm_squared() * cd * d * l;
    for law in ["paper", "cross_flow"] {
        // across: along the orbit normal, every point at the same altitude
        let (f, _) = thread_drag(&tether_scene(h, l, 20, [0.0, 0.0, 1.0], law));
        let total: Vec3 = f.iter().sum();
        assert!(
            (total + v.normalize() * cylinder).norm() < 1e-6 * cylinder,
            "{law}: {total:?}, expected {cylinder} N against the flow"
        );
        // along the flow: nothing normal to the thread
        let (f, _) = thread_drag(&tether_scene(h, l, 20, [0.0, 1.0, 0.0], law));
        let total: Vec3 = f.iter().sum();
        assert!(total.norm() < 1e-6 * cylinder, "{law}: {total:?}");
    }
}

#[test]
fn a_tilted_tether_in_a_density_gradient_feels_the_integrated_drag_and_torque() {
    // 2 km at 45 deg between the radial and the orbit normal, 165 km up,
    // inside the 150-180 km band (scale height 22.5 km): the lower end
    // meets 6% more density. The
    // truth: q(s) = 1/2 rho(h0 - s cos 45) v^2 c_d D along the thread,
    // its force and moment about the upper end, integrated by Simpson
    let (h, l, d, cd, n) = (165e3, 2000.0, 0.003, 1.2, 200);
    let c = std::f64::consts::FRAC_1_SQRT_2;
    // ECI x is up at the reference point: down and along +z
    let dir = [-c, 0.0, c];
    let v = flow(h);
    let q = |s: f64| {
        0.5 * tethernet::environment::atmosphere::exponential_density(h - s * c)
            * v.norm_squared()
            * cd
            * d
    };
    let k = 20_000;
    let simpson = |g: &dyn Fn(f64) -> f64| {
        let w = l / k as f64;
        (0..=k)
            .map(|i| {
                let c = if i == 0 || i == k {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                c * g(i as f64 * w)
            })
            .sum::<f64>()
            * w
            / 3.0
    };
    let force = simpson(&q);
    let moment = simpson(&|s| s * q(s));
    let (f, r) = thread_drag(&tether_scene(h, l, n, dir, "paper"));
    let total: Vec3 = f.iter().sum();
    // about the upper end: the chaser's tether point, at the reference point
    let torque: Vec3 = f.iter().zip(&r).map(|(f, r)| r.cross(f)).sum();
    let e = Vec3::from(dir);
    let want_f = -v.normalize() * force;
    let want_tau = e.cross(&want_f) * (moment / force);
    assert!(
        (total - want_f).norm() < 1e-4 * force,
        "{total:?} vs {want_f:?}"
    );
    assert!(
        (torque - want_tau).norm() < 1e-4 * want_tau.norm(),
        "{torque:?} vs {want_tau:?}"
    );
    // the gradient is in the physics: the denser lower half pulls the
    // centre of pressure 15 m below the middle (uniform density: at it)
    assert!(
        moment / force > 0.5 * l * (1.0 + 1e-2),
        "{}",
        moment / force
    );
}

/// Two tumbling boxes on a 50 m tether in a 300 km orbit through the
/// Earth's shadow, with every orbital effect on.
fn everything_on_scene(atmosphere: &str) -> String {
    format!(
        r#"
name = "all-effects"
effects = ["gravity", "j2", "gravity_gradient", "drag", "srp"]
[orbit]
epoch = "2022-03-20T15:33:00Z"
[orbit.elements]
a_m = {a}
i_deg = 51.6
[drag]
atmosphere = "{atmosphere}"
[chaser]
mass_kg = 100.0
inertia_kg_m2 = [12.0, 18.0, 25.0]
size_m = [1.0, 1.2, 0.8]
tether_point_body_m = [0.0, 0.6, 0.0]
[chaser.initial]
omega_body_deg_s = [0.5, -1.0, 2.0]
[target]
mass_kg = 80.0
inertia_kg_m2 = [9.0, 14.0, 6.0]
size_m = [0.8, 0.6, 1.2]
tether_point_body_m = [0.0, -0.3, 0.0]
[target.initial]
r_m = [0.0, 50.8, 0.0]
omega_body_deg_s = [-1.5, 0.7, 0.3]
[tether]
length_m = 50.0
segments = 5
diameter_m = 0.003
youngs_modulus_pa = 1e8
density_kg_m3 = 1390.0
damping_ratio = 0.05
[integrator]
method = "dopri5"
rtol = 1e-11
atol_m = 1e-9
"#,
        a = tethernet::orbit::R_EARTH + 300e3
    )
}

#[test]
fn the_ledger_closes_over_an_orbit_with_every_effect_on() {
    // the books: kinetic + elastic + point-mass, J2 and gradient potential
    // + dissipated - drag and srp work stay at their start; drag's work is
    // ~2e5 J here, so leaving it out fails by far (measured drift: 4e-5 J)
    for atmosphere in ["exponential", "nrlmsise00"] {
        let text = everything_on_scene(atmosphere);
        let mut sim = tethernet::sim::Simulation::new(
            &tethernet::scene::parse(&text, "all-effects").unwrap(),
        )
        .unwrap();
        let e0 = sim.energy();
        let a = tethernet::orbit::R_EARTH + 300e3;
        let period = std::f64::consts::TAU * (a.powi(3) / tethernet::orbit::MU_EARTH).sqrt();
        let (mut worst, mut dark, mut taut) = (0.0_f64, false, false);
        for k in 1..=200 {
            sim.advance_to(period * k as f64 / 200.0).unwrap();
            let drift = sim.energy().balance_j() - e0.balance_j();
            worst = worst.max(drift.abs());
            let o = sim.outputs();
            dark |= o.sunlit == 0.0;
            taut |= o.tether_tension_n > 0.0;
        }
        let e = sim.energy();
        eprintln!(
            "{atmosphere}: E0 {:.4e} J, environment work {:.4e} J, dissipated {:.3e} J, worst drift {worst:.3e} J",
            e0.balance_j(),
            e.environment_work_j,
            e.dissipated_j
        );
        assert!(
            dark && taut,
            "the orbit crosses the shadow and the tether pulls"
        );
        assert!(e.environment_work_j < -1e4, "drag took energy out");
        assert!(worst < 1e-6 * e0.balance_j().abs(), "{worst} J");
        // and far tighter than the issue's 1e-6 of E0: 1e-8 of the work
        assert!(worst < 1e-8 * e.environment_work_j.abs(), "{worst} J");
    }
}

/// [`everything_on_scene`] under verlet, its slow forces every `slow_s`
/// (None: the scene's `effects` without drag and srp).
fn verlet_scene(slow_s: Option<f64>) -> String {
    // a stiffer tether than the dopri5 scene: ~2 ms substeps, five per interval
    let text = everything_on_scene("exponential")
        .replace("youngs_modulus_pa = 1e8", "youngs_modulus_pa = 2e10")
        .replace(
            "method = \"dopri5\"\nrtol = 1e-11\natol_m = 1e-9",
            &format!(
                "method = \"verlet\"\nslow_step_s = {}",
                slow_s.unwrap_or(0.0)
            ),
        );
    match slow_s {
        Some(_) => text,
        None => text
            .replace(", \"drag\", \"srp\"]", "]")
            .replace("[drag]\natmosphere = \"exponential\"\n", ""),
    }
}

/// The `deorbit` preset at verlet `safety` with its slow forces every
/// `slow_s` (0: every substep), with or without drag and srp
/// (`environment`), after 20 s of the 800 N burn: the chaser's ECI position
/// and the relative position [m].
fn deorbit_burn(safety: f64, slow_s: f64, environment: bool) -> (Vec3, Vec3) {
    let preset = tethernet::scene::PRESETS
        .iter()
        .find(|(n, _)| *n == "deorbit")
        .unwrap()
        .1;
    // 20 segments as measured below (fewer take longer substeps and the
    // kicks' share grows: at 10 segments 1.7%, a seventh of the step's effect)
    let mut text = preset.replace("segments = 5 ", "segments = 20 ").replace(
        "[integrator]",
        &format!("[integrator]\nsafety = {safety}\nslow_step_s = {slow_s}"),
    );
    if !environment {
        assert!(
            text.contains(", \"drag\", \"srp\""),
            "the preset's effects changed"
        );
        text = text.replace(", \"drag\", \"srp\"", "");
        let (a, b) = (
            text.find("[drag]").unwrap(),
            text.find("[body_contact]").unwrap(),
        );
        text.replace_range(a..b, "");
    }
    let mut sim =
        tethernet::sim::Simulation::new(&tethernet::scene::parse(&text, "deorbit").unwrap())
            .unwrap();
    sim.set_inputs(tethernet::forces::external::Inputs {
        thrust_n: 800.0,
        ..Default::default()
    })
    .unwrap();
    for k in 1..=200 {
        sim.advance_to(0.1 * k as f64).unwrap();
    }
    let o = sim.outputs();
    (Vec3::from(o.chaser_r_eci_m), Vec3::from(o.rel_r_lvlh_m))
}

#[test]
fn slow_force_kicks_follow_the_forces_of_every_substep() {
    // the taut tether of the burn: drag and srp kicked every 10 ms (~150
    // substeps) against evaluated at every substep. The kicks move the
    // stack by less than 1% of what the environment moves it in 20 s
    // (measured: 0.15%), and by a tenth of what a 10% shorter substep
    // does (measured: a twentieth)
    let every = deorbit_burn(0.9, 0.0, true);
    let kicked = deorbit_burn(0.9, 0.01, true);
    let other_step = deorbit_burn(0.8, 0.0, true);
    let off = deorbit_burn(0.9, 0.0, false);
    let d = |a: &(Vec3, Vec3), b: &(Vec3, Vec3)| (a.0 - b.0).norm() + (a.1 - b.1).norm();
    let (moved, apart, step) = (d(&every, &off), d(&kicked, &every), d(&other_step, &every));
    eprintln!(
        "environment moves the stack {moved:.3e} m; kicks change it by {apart:.3e} m, a 10% shorter substep by {step:.3e} m"
    );
    assert!(moved > 1e-6, "{moved} m");
    assert!(apart < 1e-2 * moved, "{apart} m of {moved} m");
    assert!(apart < 0.1 * step, "{apart} m against {step} m");
}

#[test]
fn gravity_kicks_follow_gravity_at_every_substep() {
    // without drag and srp the slow stages are the gravity field's (point
    // mass difference, J2, gradient): kicked every 10 ms (~150 substeps)
    // against evaluated at every substep, after 20 s of the burn, the
    // stack moves by less than a tenth of what a 10% shorter substep does
    let every = deorbit_burn(0.9, 0.0, false);
    let kicked = deorbit_burn(0.9, 0.01, false);
    let other_step = deorbit_burn(0.8, 0.0, false);
    let d = |a: &(Vec3, Vec3), b: &(Vec3, Vec3)| (a.0 - b.0).norm() + (a.1 - b.1).norm();
    let (apart, step) = (d(&kicked, &every), d(&other_step, &every));
    eprintln!(
        "gravity kicks change the stack by {apart:.3e} m, a 10% shorter substep by {step:.3e} m"
    );
    assert!(apart > 0.0, "the kicks took over");
    assert!(apart < 0.1 * step, "{apart} m against {step} m");
}

#[test]
fn the_ledger_closes_with_slow_force_kicks() {
    // verlet with the kicks over 300 s of the tumbling stack: the books
    // close to 1e-6 of the environment's work, within twice their drift
    // without the kicks (whose run must differ: the split engaged)
    let run = |slow: f64| {
        let text = verlet_scene(Some(slow));
        let mut sim =
            tethernet::sim::Simulation::new(&tethernet::scene::parse(&text, "verlet").unwrap())
                .unwrap();
        let e0 = sim.energy().balance_j();
        for k in 1..=30 {
            sim.advance_to(10.0 * k as f64).unwrap();
        }
        let e = sim.energy();
        (
            e.balance_j() - e0,
            e.environment_work_j,
            sim.state().y.clone(),
        )
    };
    let (kicked, work, y_kicked) = run(0.01);
    let (every, _, y_every) = run(0.0);
    eprintln!("ledger drift {kicked:.3e} J with kicks, {every:.3e} J without, of {work:.3e} J");
    assert_ne!(y_kicked, y_every, "the kicks took over");
    assert!(work < -1e3, "drag worked: {work} J");
    assert!(kicked.abs() < 1e-6 * work.abs(), "{kicked} J");
    assert!(
        kicked.abs() < 2.0 * every.abs() + 1e-9 * work.abs(),
        "{kicked} J vs {every} J"
    );
}

#[test]
fn a_restored_burn_continues_bit_for_bit_across_the_caches() {
    // the deorbit burn saved 0.05 s before an NRLMSISE-00 anchor (30 s) and
    // an altitude grid point: a fresh simulation restored from the bytes
    // starts with empty caches and must continue with the same bits
    let text = tethernet::scene::PRESETS
        .iter()
        .find(|(n, _)| *n == "deorbit")
        .unwrap()
        .1;
    let scene = tethernet::scene::parse(text, "deorbit").unwrap();
    let inputs = tethernet::forces::external::Inputs {
        thrust_n: 800.0,
        ..Default::default()
    };
    let mut a = tethernet::sim::Simulation::new(&scene).unwrap();
    a.set_inputs(inputs.clone()).unwrap();
    for k in 1..=599 {
        a.advance_to(0.05 * k as f64).unwrap();
    }
    let saved = a.state().encode();
    let mut b = tethernet::sim::Simulation::new(&scene).unwrap();
    b.set_state(tethernet::state::State::decode(&saved, a.state().y.len()).unwrap())
        .unwrap();
    for k in 600..=610 {
        a.advance_to(0.05 * k as f64).unwrap();
        b.advance_to(0.05 * k as f64).unwrap();
    }
    assert_eq!(a.state().y, b.state().y, "bit-identical continuation");
    assert!(a.state().y.iter().all(|x| x.is_finite()));
}
