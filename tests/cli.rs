//! The command-line runner as a user meets it: help, overrides, columns,
//! presets, bench, and errors that name the item.

use std::process::Command;

fn tethernet(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tethernet"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn tmp(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("tethernet-cli-{}-{name}", std::process::id()))
}

#[test]
fn help_lists_every_command_and_every_run_option() {
    let (ok, out, _) = tethernet(&["--help"]);
    assert!(ok);
    for c in ["check", "run", "presets", "bench"] {
        assert!(out.contains(c), "{c} missing from --help:\n{out}");
    }
    let (ok, out, _) = tethernet(&["run", "--help"]);
    assert!(ok);
    for o in [
        "--set",
        "--method",
        "--step",
        "--safety",
        "--rtol",
        "--atol",
        "--until",
        "--every",
        "--out",
        "--columns",
        "--vtk",
        "--thrust",
        "--progress",
    ] {
        assert!(out.contains(o), "{o} missing from run --help:\n{out}");
    }
}

#[test]
fn presets_lists_each_preset_with_its_description() {
    let (ok, out, _) = tethernet(&["presets"]);
    assert!(ok);
    for (name, text) in tethernet::scene::PRESETS {
        let d = tethernet::scene::parse(text, name).unwrap().description;
        assert!(out.contains(&format!("{name}\n    {d}")), "{name}:\n{out}");
    }
}

#[test]
fn set_overrides_a_scene_value_with_the_files_checks() {
    let (ok, out, _) = tethernet(&[
        "check",
        "deploy",
        "--set",
        "net.mesh_m=0.25",
        "--set",
        "bullet[1].node=8",
        "--set",
        "bullet[2].node=72",
        "--set",
        "bullet[3].node=80",
    ]);
    assert!(ok, "{out}");
    assert!(
        out.contains("nodes 77,"),
        "81 knots, 4 of them held by bullets:\n{out}"
    );
    let (ok, _, err) = tethernet(&["check", "deploy", "--set", "net.youngs_modulus_pa=-1"]);
    assert!(!ok);
    assert!(err.contains("net.youngs_modulus_pa = -1"), "{err}");
    let (ok, _, err) = tethernet(&["check", "deploy", "--set", "net.mesh_m"]);
    assert!(!ok);
    assert!(
        err.contains("--set scene.set = \"net.mesh_m\": expected key.path=VALUE"),
        "{err}"
    );
    let (ok, _, err) = tethernet(&["check", "deploy", "--method", "euler"]);
    assert!(!ok);
    assert!(
        err.contains("euler") && err.contains("verlet, rk4, dopri5 or implicit"),
        "{err}"
    );
}

#[test]
fn columns_choose_what_the_csv_holds() {
    let csv = tmp("columns.csv");
    let p = csv.to_str().unwrap();
    let args = [
        "run", "deploy", "--until", "0.1", "--every", "0.05", "--out", p,
    ];
    let (ok, _, err) = tethernet(
        &[
            &args[..],
            &["--columns", "time_s,bullet[2],knot[60],net_tension_max_n"],
        ]
        .concat(),
    );
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "time_s,bullet[2].x_m,bullet[2].y_m,bullet[2].z_m,knot[60].x_m,knot[60].y_m,knot[60].z_m,net_tension_max_n"
    );
    assert_eq!(lines.len(), 4, "rows at 0, 0.05 and 0.1 s");
    // the bullet moves at its shot speed: 2 m/s over 0.05 s at first
    let row = |k: usize| -> Vec<f64> { lines[k].split(',').map(|x| x.parse().unwrap()).collect() };
    let (a, b) = (row(1), row(2));
    let moved = ((b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2) + (b[3] - a[3]).powi(2)).sqrt();
    assert!(
        (moved / 0.05 - 2.0).abs() < 0.2,
        "bullet speed {}",
        moved / 0.05
    );
    let (ok, _, err) = tethernet(&[&args[..], &["--columns", "time_s,knot[999]"]].concat());
    assert!(!ok);
    assert!(
        err.contains("--columns knot[999]: unknown column") && err.contains("knot[0..=120]"),
        "{err}"
    );
    std::fs::remove_file(&csv).ok();
}

#[test]
fn bench_prints_a_row_for_each_integrator() {
    let (ok, out, err) = tethernet(&[
        "bench",
        "deploy",
        "--until",
        "0.02",
        "--methods",
        "verlet,dopri5",
    ]);
    assert!(ok, "{err}");
    let rows: Vec<&str> = out.lines().collect();
    assert_eq!(rows.len(), 3, "{out}");
    assert!(rows[0].contains("cpu_s_per_s") && rows[0].contains("evals"));
    for (row, m) in rows[1..].iter().zip(["verlet", "dopri5"]) {
        let f: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(f[0], m);
        assert!(f[1].parse::<f64>().unwrap() > 0.0);
        assert!(f[3].parse::<u64>().unwrap() > 0);
    }
}

#[test]
fn a_run_needs_somewhere_to_write_and_sane_times() {
    let (ok, _, err) = tethernet(&["run", "deploy", "--until", "1", "--every", "0.1"]);
    assert!(!ok);
    assert!(err.contains("--out FILE.csv, --vtk DIR"), "{err}");
    let (ok, _, err) = tethernet(&[
        "run",
        "deploy",
        "--until",
        "-1",
        "--every",
        "0.1",
        "--out",
        "/dev/null",
    ]);
    assert!(!ok);
    assert!(err.contains("--until = -1"), "{err}");
}
