//! Final-state fingerprints for refactors that must not change a number.
//!
//! Runs every preset with every integrator over a short span (inputs on,
//! winches reeling where the scene has them), the IOD capture through its
//! first contacts with each integrator, and the capture + tow of
//! `bench_iod`; prints one FNV-1a hash per run over every number of the
//! state (in a form that does not depend on the codec), the outputs and the
//! segment tensions. Two builds that print the same lines computed the same
//! bits.
//!
//! `cargo run --release --example fingerprint [-- --tow 30]`

use tethernet::forces::external::Inputs;
use tethernet::math::Vec3;
use tethernet::scene::{Method, Overrides};
use tethernet::sim::Simulation;
use tethernet::state::State;

mod common;
use common::{IOD_COMM_S, IodHostLaw, arg};

fn fnv(h: u64, bytes: &[u8]) -> u64 {
    bytes
        .iter()
        .fold(h, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

/// Every number of the state, in a form that does not depend on the codec.
fn state_text(sim: &Simulation) -> String {
    let s = sim.state();
    let bits = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{:016x}", x.to_bits()))
            .collect::<String>()
    };
    let r = &s.reference;
    format!(
        "t {:016x} y {} ref {:?} {:?} {:?} {:?} in {:?} {:?} {:?} {} reel {} solver {:?} {:?} work {:?} rec {} imp {}",
        s.t_s.to_bits(),
        bits(&s.y),
        r.t_anchor_s,
        r.r_eci_m,
        r.v_eci_m_s,
        r.mu_m3_s2,
        s.inputs.thrust_n,
        s.inputs.rcs_force_body_n,
        s.inputs.control_torque_body_n_m,
        bits(&s.inputs.winch_reeled_m[..sim.model().winches().min(s.inputs.winch_reeled_m.len())]),
        bits(&s.closing_reeled_m),
        s.solver.h_next_s,
        s.solver.err_prev,
        s.work,
        s.recenterings,
        s.contact_impact
    )
}

/// Every output, field by field (bullets: the scene's).
fn outputs_text(sim: &mut Simulation) -> String {
    let bullets = sim.model().roles.bullets.len();
    let o = sim.outputs();
    let e = o.energy;
    format!(
        "{:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
        o.tether_tension_n,
        o.tether_tension_max_n,
        o.net_tension_max_n,
        o.closing_tension_max_n,
        o.rel_r_lvlh_m,
        o.rel_v_lvlh_m_s,
        o.rel_distance_m,
        o.chaser_r_eci_m,
        o.chaser_v_eci_m_s,
        o.chaser_q_eci_to_body,
        o.chaser_omega_body_rad_s,
        o.target_q_eci_to_body,
        o.target_omega_body_rad_s,
        o.target_h_body_n_m_s,
        o.target_h_tow_axial_n_m_s,
        o.target_h_tow_cross_n_m_s,
        &o.bullet_r_lvlh_m[..bullets],
        o.contact_force_n,
        o.contact_torque_n_m,
        o.contact_count,
        o.contact_impact,
        e.kinetic_j,
        e.elastic_j,
        e.potential_j,
        e.dissipated_j,
        e.external_work_j
    )
}

fn fingerprint(sim: &mut Simulation) -> u64 {
    let mut h = fnv(0xcbf2_9ce4_8422_2325, state_text(sim).as_bytes());
    h = fnv(h, outputs_text(sim).as_bytes());
    for t in sim.tensions() {
        h = fnv(h, &t.to_le_bytes());
    }
    h
}

/// Chaser inputs on; the winches reel from 0.1 s.
fn short_inputs(t: f64) -> Inputs {
    let mut inputs = Inputs {
        thrust_n: 5.0,
        rcs_force_body_n: Vec3::new(0.1, -0.2, 0.05),
        control_torque_body_n_m: Vec3::new(0.01, 0.0, -0.02),
        winch_reeled_m: vec![0.0; 4],
    };
    if t >= 0.1 {
        for (w, x) in inputs.winch_reeled_m.iter_mut().zip([0.05, 0.02, 0.0, 0.1]) {
            *w = x * (t - 0.05) / 0.1;
        }
    }
    inputs
}

/// Advance `sim` in 0.01 s steps to `t_end` with [`short_inputs`].
fn run_short(sim: &mut Simulation, t_end: f64) -> Result<(), String> {
    let comm = 0.01;
    while sim.time() < t_end - 1e-9 {
        let k = (sim.time() / comm).round() as usize;
        sim.set_inputs(short_inputs(k as f64 * comm))
            .map_err(|e| e.to_string())?;
        let _ = sim.take_warnings();
        sim.advance_to((k + 1) as f64 * comm)
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// A short run of `preset` with `method` to `t_end` [s].
fn short_run(preset: &str, method: Option<Method>, t_end: f64) -> Result<u64, String> {
    let ov = Overrides {
        method,
        ..Default::default()
    };
    let mut sim = Simulation::from_source(preset, None, &ov).map_err(|e| e.to_string())?;
    run_short(&mut sim, t_end)?;
    Ok(fingerprint(&mut sim))
}

/// Save mid-reel, run on, restore the decoded state and run again (the two
/// ends must agree), then reset and rerun the start: every way a state
/// comes back into a simulation.
fn restore_run(preset: &str, method: Option<Method>) -> Result<u64, String> {
    let ov = Overrides {
        method,
        ..Default::default()
    };
    let mut sim = Simulation::from_source(preset, None, &ov).map_err(|e| e.to_string())?;
    run_short(&mut sim, 0.2)?;
    let saved = sim.state().encode();
    run_short(&mut sim, 0.3)?;
    let first = fingerprint(&mut sim);
    let state = State::decode(&saved, sim.state().y.len())?;
    sim.set_state(state).map_err(|e| e.to_string())?;
    run_short(&mut sim, 0.3)?;
    let again = fingerprint(&mut sim);
    if again != first {
        return Err(format!(
            "restored run differs: {first:016x} vs {again:016x}"
        ));
    }
    sim.reset();
    run_short(&mut sim, 0.1)?;
    Ok(fnv(first, &fingerprint(&mut sim).to_le_bytes()))
}

/// The IOD capture under the host law of bench_iod, towing for `tow_s`,
/// cut at `max_s` [s].
fn capture(method: Option<Method>, tow_s: f64, max_s: f64) -> Result<u64, String> {
    let ov = Overrides {
        method,
        ..Default::default()
    };
    let mut sim = Simulation::from_source("iod", None, &ov).map_err(|e| e.to_string())?;
    let mut law = IodHostLaw::new(&sim, tow_s);
    let mut k = 0u64;
    loop {
        let t = k as f64 * IOD_COMM_S;
        if t >= max_s - 1e-9 {
            break;
        }
        let Some(inputs) = law.inputs_at(&mut sim, t) else {
            break;
        };
        sim.set_inputs(inputs).map_err(|e| e.to_string())?;
        let _ = sim.take_warnings();
        k += 1;
        sim.advance_to(k as f64 * IOD_COMM_S)
            .map_err(|e| e.to_string())?;
    }
    Ok(fingerprint(&mut sim))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let tow_s = arg(&args, "--tow").unwrap_or(30.0);
    let methods = [
        ("scene", None),
        ("verlet", Some(Method::Verlet)),
        ("rk4", Some(Method::Rk4)),
        ("dopri5", Some(Method::Dopri5)),
        ("implicit", Some(Method::Implicit)),
    ];
    let mut all = 0xcbf2_9ce4_8422_2325u64;
    let mut line = |name: String, r: Result<u64, String>| {
        let text = match r {
            Ok(h) => format!("{h:016x}"),
            Err(e) => format!("error {e}"),
        };
        all = fnv(all, text.as_bytes());
        println!("{name:32} {text}");
    };
    for preset in ["deploy", "tug", "iod", "iod_fixed_point", "deorbit"] {
        for (mname, m) in methods {
            line(format!("{preset}/{mname} 0.3 s"), short_run(preset, m, 0.3));
        }
    }
    for (preset, (mname, m)) in [
        ("iod", methods[1]),
        ("iod", methods[4]),
        ("tug", methods[3]),
    ] {
        line(format!("{preset}/{mname} restored"), restore_run(preset, m));
    }
    for (mname, m) in [
        ("implicit", Some(Method::Implicit)),
        ("dopri5", Some(Method::Dopri5)),
        ("rk4", Some(Method::Rk4)),
    ] {
        line(format!("iod capture/{mname} 2.5 s"), capture(m, 0.0, 2.5));
    }
    line(
        format!("iod capture + {tow_s} s tow/verlet"),
        capture(None, tow_s, f64::INFINITY),
    );
    println!("{:32} {all:016x}", "all");
}
