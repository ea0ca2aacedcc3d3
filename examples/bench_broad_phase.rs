//! Broad-phase cost per step on a 3,025-knot net (55 x 55 knots, mesh
//! 0.04 m, perturbed), billowing and drifting, against a target's bounding
//! sphere (0.5 m cube: radius 0.433 m) far away (20 m) and near (inside the
//! net's hull). Rows: brute force (every knot against the target, O(N));
//! eager refit + query (O(N) refit, O(1) / O(k log N) query); lazy fat-root
//! query (O(1) far, refit only when the drift bound eats the gap; near,
//! fat descent with a refit every margin / drift steps). Ends by
//! checking every mode's contact set against brute force and that the lazy
//! far query is cheaper than brute force.
//!
//! `cargo run --release --example bench_broad_phase`
//! Times are this thread's CPU time; ratios between rows are the figures.

use tethernet::contact::broad::SphereTree;
use tethernet::math::Vec3;

mod common;
use common::cpu_seconds;

const KNOTS: usize = 55;
const MESH_M: f64 = 0.04;
const LEAF_M: f64 = 0.005;
const TARGET_M: f64 = 0.433;
const DT_S: f64 = 1e-4;
const STEPS: usize = 2000;
const AMP_M: f64 = 0.05;
const OMEGA: f64 = 20.0;
const V_DRIFT: [f64; 3] = [0.5, 0.2, 2.0];
/// Lazy refit margin: a quarter of the mesh.
const MARGIN_M: f64 = 0.01;

/// Knot positions at time t: flat perturbed grid, a travelling billow of
/// amplitude AMP_M, and a uniform drift V_DRIFT.
fn positions(r0: &[Vec3], phase: &[f64], t: f64, out: &mut [Vec3]) {
    let v = Vec3::new(V_DRIFT[0], V_DRIFT[1], V_DRIFT[2]);
    for ((o, p), ph) in out.iter_mut().zip(r0).zip(phase) {
        *o = p + v * t + Vec3::new(0.0, 0.0, AMP_M * (OMEGA * t + ph).sin());
    }
}

/// CPU seconds one empty timed section costs (subtracted from each step).
fn clock_overhead_s() -> f64 {
    let reps = 20_000;
    let mut total = 0.0;
    for _ in 0..reps {
        let t0 = cpu_seconds();
        total += cpu_seconds() - t0;
    }
    total / reps as f64
}

/// Upper bound on any knot's displacement over one step [m].
fn drift_bound_m() -> f64 {
    let v = Vec3::new(V_DRIFT[0], V_DRIFT[1], V_DRIFT[2]);
    (v.norm() + AMP_M * OMEGA) * DT_S
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Brute,
    Eager,
    /// Lazy with this refit margin [m].
    Lazy(f64),
}

/// CPU seconds per step and total contacts found, target at `offset` from
/// the net's moving centre.
fn run(
    mode: Mode,
    r0: &[Vec3],
    phase: &[f64],
    offset: Vec3,
    check: bool,
    overhead_s: f64,
) -> (f64, usize, u64, usize) {
    let points: Vec<u32> = (0..r0.len() as u32).collect();
    let mut r = r0.to_vec();
    let mut tree = SphereTree::build(&points, r0);
    tree.refit(r0, LEAF_M);
    if let Mode::Lazy(margin_m) = mode {
        tree.set_refit_margin(margin_m);
    }
    let refits0 = tree.refit_count();
    let centre0 = r0[r0.len() / 2];
    let v = Vec3::new(V_DRIFT[0], V_DRIFT[1], V_DRIFT[2]);
    let mut out: Vec<u32> = Vec::with_capacity(r0.len());
    let mut found = 0usize;
    let mut mismatches = 0usize;
    let mut cpu = 0.0;
    for step in 1..=STEPS {
        let t = step as f64 * DT_S;
        positions(r0, phase, t, &mut r);
        let target = centre0 + v * t + offset;
        out.clear();
        let t0 = cpu_seconds();
        match mode {
            Mode::Brute => {
                let reach = LEAF_M + TARGET_M;
                for (i, p) in r.iter().enumerate() {
                    if (p - target).norm() <= reach {
                        out.push(i as u32);
                    }
                }
            }
            Mode::Eager => {
                tree.refit(&r, LEAF_M);
                tree.query_sphere(&target, TARGET_M, &mut out);
            }
            Mode::Lazy(_) => {
                tree.inflate(drift_bound_m());
                tree.query_sphere_lazy(&r, LEAF_M, &target, TARGET_M, &mut out);
            }
        }
        cpu += cpu_seconds() - t0 - overhead_s;
        found += out.len();
        if check {
            let mut got = out.clone();
            got.sort_unstable();
            let want: Vec<u32> = (0..r.len() as u32)
                .filter(|&i| (r[i as usize] - target).norm() <= LEAF_M + TARGET_M)
                .collect();
            if got != want {
                mismatches += 1;
            }
        }
    }
    let refits = if mode == Mode::Brute {
        0
    } else {
        tree.refit_count() - refits0
    };
    ((cpu / STEPS as f64).max(0.0), found, refits, mismatches)
}

/// Perturbed `knots x knots` grid (each knot jittered by up to 30% of the
/// mesh) and the billow phase per knot.
fn make_net(knots: usize) -> (Vec<Vec3>, Vec<f64>) {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut jitter = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.6 * MESH_M
    };
    let mut r0 = Vec::with_capacity(knots * knots);
    let mut phase = Vec::with_capacity(knots * knots);
    for i in 0..knots {
        for j in 0..knots {
            r0.push(Vec3::new(
                i as f64 * MESH_M + jitter(),
                j as f64 * MESH_M + jitter(),
                jitter(),
            ));
            phase.push(0.8 * (i as f64 * MESH_M) + 1.3 * (j as f64 * MESH_M));
        }
    }
    (r0, phase)
}

fn main() {
    let (r0, phase) = make_net(KNOTS);
    let n = r0.len();
    let far = Vec3::new(0.0, 0.0, 20.0);
    let near = Vec3::new(0.1, -0.2, 0.3);
    let overhead_s = clock_overhead_s();
    println!("{n} knots, {STEPS} steps of {DT_S:e} s, target sphere {TARGET_M} m, leaf {LEAF_M} m");
    println!(
        "clock overhead {:.0} ns per timed step (subtracted)",
        overhead_s * 1e9
    );
    println!(
        "{:<40} {:>12} {:>14} {:>8} {:>10}",
        "case", "ns/step", "contacts/step", "refits", "vs brute"
    );
    let mut rows = vec![];
    for (label, offset) in [("far (20 m)", far), ("near", near)] {
        let brute = run(Mode::Brute, &r0, &phase, offset, false, overhead_s);
        for (name, mode) in [
            ("brute force O(N)", Mode::Brute),
            ("eager refit + query", Mode::Eager),
            ("lazy, refit margin 0", Mode::Lazy(0.0)),
            ("lazy, refit margin 0.01 m", Mode::Lazy(MARGIN_M)),
        ] {
            let row = if mode == Mode::Brute {
                brute
            } else {
                run(mode, &r0, &phase, offset, false, overhead_s)
            };
            println!(
                "{:<40} {:>12.0} {:>14.1} {:>8} {:>10.3}",
                format!("{label}: {name}"),
                row.0 * 1e9,
                row.1 as f64 / STEPS as f64,
                row.2,
                row.0 / brute.0
            );
            rows.push((offset == far, mode, row));
        }
    }

    // correctness: every mode finds exactly the brute-force set
    for offset in [far, near] {
        for mode in [Mode::Eager, Mode::Lazy(0.0), Mode::Lazy(MARGIN_M)] {
            let (_, _, _, bad) = run(mode, &r0, &phase, offset, true, overhead_s);
            assert_eq!(
                bad, 0,
                "steps with a contact set different from brute force"
            );
        }
    }
    let cost = |far_case: bool, mode: Mode| {
        rows.iter()
            .find(|(f, m, _)| *f == far_case && *m == mode)
            .map(|r| r.2)
            .expect("row")
    };
    let (lazy_far, brute_far) = (cost(true, Mode::Lazy(0.0)), cost(true, Mode::Brute));
    assert_eq!(lazy_far.2, 0, "the lazy far query refitted");
    assert!(
        lazy_far.0 < 0.1 * brute_far.0,
        "lazy far {:.0} ns not well below brute force {:.0} ns",
        lazy_far.0 * 1e9,
        brute_far.0 * 1e9
    );
    let lazy_near = cost(false, Mode::Lazy(MARGIN_M));
    assert!(lazy_near.1 > 0, "near target found no knot");
    assert!(
        lazy_near.2 < STEPS as u64 / 5,
        "lazy near refitted {} times",
        lazy_near.2
    );

    // scaling at a fixed mesh and target: brute force grows with N, the
    // lazy far query stays O(1), the lazy near query with the candidate
    // count k (fixed here) and log N, plus refits every margin / drift steps
    println!(
        "\n{:>8} {:>14} {:>14} {:>14} {:>14}",
        "knots", "brute ns", "lazy far ns", "brute near ns", "lazy near ns"
    );
    for knots in [21usize, 55, 101] {
        let (r0, phase) = make_net(knots);
        let bf = run(Mode::Brute, &r0, &phase, far, false, overhead_s);
        let lf = run(Mode::Lazy(MARGIN_M), &r0, &phase, far, false, overhead_s);
        let bn = run(Mode::Brute, &r0, &phase, near, false, overhead_s);
        let ln = run(Mode::Lazy(MARGIN_M), &r0, &phase, near, false, overhead_s);
        println!(
            "{:>8} {:>14.0} {:>14.0} {:>14.0} {:>14.0}",
            knots * knots,
            bf.0 * 1e9,
            lf.0 * 1e9,
            bn.0 * 1e9,
            ln.0 * 1e9
        );
    }
    println!(
        "checks passed: contact sets equal brute force, lazy far query O(1), lazy near refits rarely"
    );
}
