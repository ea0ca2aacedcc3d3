//! Every scene error path: a valid small inline scene, one key perturbed per
//! test, and the message checked for its path, value and expectation. Ends
//! with a property test: hundreds of random mutations of the presets never
//! panic while building.

use tethernet::model::Model;
use tethernet::scene::{self, Overrides, SceneError};
use tethernet::sim::Simulation;

/// A small scene that uses every table: orbit, effects, both bodies, a
/// tether from the chaser to the net centre, a 3 x 3 knot net, 4 bullets.
/// Lines are unique so a test can replace exactly one.
const BASE: &str = r#"
name = "base"
effects = ["gravity", "j2", "gravity_gradient"]

[orbit]
recenter_distance_m = 10000.0
[orbit.elements]
a_m = 7000000.0
e = 0.001
i_deg = 51.6

[chaser]
mass_kg = 100.0
inertia_kg_m2 = [10.0, 12.0, 14.0]
size_m = [1.0, 1.0, 1.0]
tether_point_body_m = [0.0, 0.5, 0.0]
thrust_axis_body = [0.0, -1.0, 0.0]
[chaser.initial]
frame = "lvlh"
q_frame_to_body = [0.0, 0.0, 0.0, 1.0]

[target]
mass_kg = 80.0
inertia_kg_m2 = [[3.0, 0.1, 0.0], [0.1, 3.0, 0.0], [0.0, 0.0, 3.0]]
size_m = [0.5, 0.5, 0.5]
[target.initial]
r_m = [0.0, 4.0, 0.0]
omega_body_deg_s = [1.0, -5.0, 1.0]

[tether]
length_m = 2.0
segments = 4
diameter_m = 0.002
youngs_modulus_pa = 25e9
density_kg_m3 = 1390.0
damping_ratio = 0.3
from = "chaser"
to = "net"

[net]
topology = "planar"
size_m = 0.4
mesh_m = 0.2
mass_kg = 0.02
youngs_modulus_pa = 24e9
density_kg_m3 = 1300.0
damping_ratio = 0.25
[net.threads]
perimeter_diameter_m = 0.002
median_diameter_m = 0.0021
other_diameter_m = 0.0005
[net.initial]
center_m = [0.0, 1.0, 0.0]
shoot_axis = [0.0, 1.0, 0.0]
fold_scale = 0.5
velocity_m_s = [0.0, 0.0, 0.0]

[[bullet]]
mass_kg = 0.070
inertia_kg_m2 = [2e-5, 2e-5, 1e-5]
node = 0
speed_m_s = 2.0
divergence_deg = 30.0
[[bullet]]
mass_kg = 0.071
inertia_kg_m2 = [2.1e-5, 2.1e-5, 1.1e-5]
node = 2
speed_m_s = 2.1
divergence_deg = 31.0
[[bullet]]
mass_kg = 0.072
inertia_kg_m2 = [2.2e-5, 2.2e-5, 1.2e-5]
node = 6
speed_m_s = 2.2
divergence_deg = 32.0
[[bullet]]
mass_kg = 0.073
inertia_kg_m2 = [2.3e-5, 2.3e-5, 1.3e-5]
node = 8
speed_m_s = 2.3
divergence_deg = 33.0

[integrator]
method = "rk4"
step_s = 1e-4
"#;

fn build(text: &str) -> Result<Model, SceneError> {
    let scene = scene::parse(text, "inline")?;
    Model::build(&scene).map(|(m, _)| m)
}

/// The message of a scene that must fail.
fn err(text: &str) -> String {
    match build(text) {
        Ok(_) => panic!("scene built, but it should fail:\n{text}"),
        Err(e) => e.to_string(),
    }
}

/// `text` with the one occurrence of `old` replaced (a missing or repeated
/// `old` fails the test, so no perturbation silently does nothing).
fn set_in(text: &str, old: &str, new: &str) -> String {
    assert_eq!(
        text.matches(old).count(),
        1,
        "`{old}` must occur exactly once"
    );
    text.replacen(old, new, 1)
}

fn set(old: &str, new: &str) -> String {
    set_in(BASE, old, new)
}

/// `text` without table `[name]`, its sub-tables and its `[[name]]` entries.
fn without(text: &str, name: &str) -> String {
    let mut out = String::new();
    let mut skipping = false;
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with('[') {
            let header = t.trim_matches(|c| c == '[' || c == ']');
            skipping = header == name || header.starts_with(&format!("{name}."));
        }
        if !skipping {
            out.push_str(line);
            out.push('\n');
        }
    }
    assert_ne!(out.len(), text.len() + 1, "no table [{name}] to remove");
    out
}

/// 1-based line of the one line of `text` that starts with `start`.
fn line_of(text: &str, start: &str) -> usize {
    let found: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with(start))
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(found.len(), 1, "`{start}` must start exactly one line");
    found[0]
}

fn assert_has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message `{msg}` lacks `{p}`");
    }
}

// --- the base scene itself ------------------------------------------------

#[test]
fn base_scene_builds_with_the_expected_counts() {
    let m = build(BASE).expect("BASE is valid");
    // 9 knots, 4 held by bullets; 3 tether beads; 12 net + 4 tether threads
    assert_eq!(m.n_nodes(), 5 + 3);
    assert_eq!(m.rigging.segments.len(), 12 + 4);
    assert_eq!(m.bodies.len(), 2 + 4);
}

// --- syntax, unknown, missing and mistyped keys ---------------------------

#[test]
fn invalid_toml_syntax_names_the_origin_and_line() {
    let text = set("mass_kg = 100.0", "mass_kg = = 100.0");
    let line = line_of(&text, "mass_kg = =");
    assert_eq!(
        err(&text),
        format!("inline: invalid TOML: extra `=`, expected nothing (line {line}, column 11)")
    );
}

#[test]
fn duplicate_table_names_the_key_and_line() {
    let text = set("[net.threads]", "[net.threads]\n[net.threads]");
    // the second header, just above the first key of the table
    let at = line_of(&text, "perimeter_diameter_m") - 1;
    assert_eq!(
        err(&text),
        format!("inline: invalid TOML: duplicate key at `threads` (line {at}, column 6)")
    );
}

#[test]
fn unknown_top_level_key_is_named_with_its_line() {
    let text = set("name = \"base\"", "name = \"base\"\ncolour = 1");
    let msg = err(&text);
    assert_has(
        &msg,
        &[
            "unknown field `colour`",
            &format!("(line {}, column 1)", line_of(&text, "colour")),
        ],
    );
}

#[test]
fn unknown_nested_key_is_named_with_its_table_and_line() {
    let text = set(
        "other_diameter_m = 0.0005",
        "other_diameter_m = 0.0005\nextra_m = 1.0",
    );
    let msg = err(&text);
    let at = format!("(line {}, column 1)", line_of(&text, "extra_m"));
    assert_has(
        &msg,
        &[
            "net.threads.extra_m: unknown field `extra_m`, expected one of `perimeter_diameter_m`",
            &at,
        ],
    );
}

#[test]
fn unknown_key_in_an_array_of_tables_names_the_entry() {
    let msg = err(&set("node = 6", "node = 6\nnodes = 7"));
    assert_has(&msg, &["bullet[2]", "unknown field `nodes`"]);
}

#[test]
fn missing_key_names_its_table() {
    let text = set("mesh_m = 0.2\n", "");
    let at = format!("(line {}, column 1)", line_of(&text, "[net]"));
    assert_eq!(err(&text), format!("net: missing field `mesh_m` {at}"));
}

#[test]
fn missing_top_level_key_names_the_origin() {
    // the span of a missing key is its whole table: here the document
    assert_eq!(
        err(&set("name = \"base\"\n", "")),
        "inline: missing field `name` (line 1, column 1)"
    );
}

#[test]
fn wrong_type_names_key_value_and_expected_type() {
    let text = set("segments = 4", "segments = \"four\"");
    let at = format!("(line {}, column 12)", line_of(&text, "segments"));
    assert_eq!(
        err(&text),
        format!("tether.segments: invalid type: string \"four\", expected usize {at}")
    );
}

#[test]
fn negative_integer_count_is_a_type_error() {
    let msg = err(&set("node = 2", "node = -2"));
    assert_has(&msg, &["bullet[1].node", "-2", "usize"]);
}

#[test]
fn float_where_integer_expected_is_a_type_error() {
    let msg = err(&set("segments = 4", "segments = 1e300"));
    assert_has(
        &msg,
        &[
            "tether.segments",
            "invalid type: floating point",
            "expected usize",
        ],
    );
}

#[test]
fn unknown_enum_value_lists_the_choices() {
    let msg = err(&set("to = \"net\"", "to = \"moon\""));
    assert_has(
        &msg,
        &[
            "tether.to",
            "unknown variant `moon`",
            "`chaser`, `target`, `net`",
        ],
    );
}

#[test]
fn unknown_effect_lists_the_choices() {
    let msg = err(&set(
        "effects = [\"gravity\", \"j2\", \"gravity_gradient\"]",
        "effects = [\"gravity\", \"aero\"]",
    ));
    assert_has(
        &msg,
        &[
            "effects[1]",
            "unknown variant `aero`",
            "`gravity`, `j2`, `gravity_gradient`",
            "`drag`, `srp`",
        ],
    );
}

#[test]
fn empty_array_for_a_vector_is_a_length_error() {
    let msg = err(&set("size_m = [1.0, 1.0, 1.0]", "size_m = []"));
    assert_has(
        &msg,
        &[
            "chaser.size_m",
            "invalid length 0, expected an array of length 3",
        ],
    );
}

#[test]
fn inertia_of_wrong_shape_says_both_accepted_shapes() {
    let msg = err(&set(
        "inertia_kg_m2 = [10.0, 12.0, 14.0]",
        "inertia_kg_m2 = [10.0, 12.0]",
    ));
    assert_has(
        &msg,
        &[
            "chaser.inertia_kg_m2",
            "expected principal moments [Ixx, Iyy, Izz] or a 3 x 3 matrix",
        ],
    );
}

// --- net geometry ---------------------------------------------------------

#[test]
fn negative_mesh_is_refused() {
    assert_eq!(
        err(&set("mesh_m = 0.2", "mesh_m = -0.2")),
        "net.mesh_m = -0.2: must be > 0 m"
    );
}

#[test]
fn zero_net_size_is_refused() {
    assert_eq!(
        err(&set("size_m = 0.4", "size_m = 0.0")),
        "net.size_m = 0: must be > 0 m"
    );
}

#[test]
fn size_over_mesh_not_an_integer_is_refused() {
    let msg = err(&set("mesh_m = 0.2", "mesh_m = 0.3"));
    assert_has(
        &msg,
        &[
            "net.mesh_m = 0.3: net.size_m / net.mesh_m = 1.333",
            "must be an integer >= 1 (cells a side)",
        ],
    );
}

#[test]
fn odd_cell_count_builds() {
    // issue 11: any whole cell count; 3 cells of 0.25 m make 4 x 4 knots
    let text = set_in(
        &set_in(
            &set("size_m = 0.4", "size_m = 0.75"),
            "mesh_m = 0.2",
            "mesh_m = 0.25",
        ),
        "mass_kg = 0.02",
        "mass_kg = 0.05",
    );
    let m = build(&text).expect("a 3-cell net builds");
    assert_eq!(m.roles.net_side, 4);
}

#[test]
fn cell_count_below_one_is_refused() {
    assert_eq!(
        err(&set("size_m = 0.4", "size_m = 0.1")),
        "net.mesh_m = 0.2: net.size_m / net.mesh_m = 0.5 must be an integer >= 1 (cells a side)"
    );
}

#[test]
fn huge_net_is_capped_with_a_clear_error() {
    let msg = err(&set("mesh_m = 0.2", "mesh_m = 1e-6"));
    assert_eq!(
        msg,
        "net.mesh_m = 0.000001: net.size_m / net.mesh_m = 400000.00000000006 cells a side; at most 1000"
    );
}

#[test]
fn subnormal_mesh_gives_the_cap_error_not_a_panic() {
    let msg = err(&set("mesh_m = 0.2", "mesh_m = 1e-320"));
    assert_has(&msg, &["net.mesh_m", "cells a side; at most 1000"]);
}

#[test]
fn net_thread_diameter_must_be_positive() {
    assert_eq!(
        err(&set(
            "other_diameter_m = 0.0005",
            "other_diameter_m = -0.0005"
        )),
        "net.threads.other_diameter_m = -0.0005: must be > 0 m"
    );
}

#[test]
fn zero_shoot_axis_is_refused() {
    assert_eq!(
        err(&set(
            "shoot_axis = [0.0, 1.0, 0.0]",
            "shoot_axis = [0.0, 0.0, 0.0]"
        )),
        "net.initial.shoot_axis = [0.0, 0.0, 0.0]: must be a non-zero direction"
    );
}

#[test]
fn fold_scale_outside_zero_one_is_refused() {
    assert_eq!(
        err(&set("fold_scale = 0.5", "fold_scale = 1.5")),
        "net.initial.fold_scale = 1.5: must be in (0, 1]"
    );
    assert_eq!(
        err(&set("fold_scale = 0.5", "fold_scale = 0.0")),
        "net.initial.fold_scale = 0: must be in (0, 1]"
    );
}

#[test]
fn net_mass_below_thread_mass_is_refused() {
    // 8 perimeter threads of 2 mm and 4 medians of 2.1 mm, 0.2 m each, 1300 kg/m^3
    let area = |d: f64| std::f64::consts::PI * d * d / 4.0;
    let threads_kg = 1300.0 * 0.2 * (8.0 * area(0.002) + 4.0 * area(0.0021));
    let msg = err(&set("mass_kg = 0.02", "mass_kg = 0.001"));
    assert_has(
        &msg,
        &[
            "net.mass_kg = 0.001: must be >= the thread mass",
            &format!("{threads_kg:.6} kg"),
        ],
    );
}

#[test]
fn node_whose_lumped_mass_underflows_to_zero_is_refused() {
    // a subnormal density makes every thread weigh 0 kg; without mass_kg the knots have none
    let text = set_in(
        &set("density_kg_m3 = 1300.0", "density_kg_m3 = 1e-320"),
        "mass_kg = 0.02\n",
        "",
    );
    let msg = err(&text);
    assert_has(
        &msg,
        &["net = knot (0, 1): lumped mass 0 kg must be finite and > 0"],
    );
}

#[test]
fn net_material_is_validated() {
    assert_eq!(
        err(&set("youngs_modulus_pa = 24e9", "youngs_modulus_pa = 0.0")),
        "net.youngs_modulus_pa = 0: must be > 0 Pa"
    );
    assert_eq!(
        err(&set("density_kg_m3 = 1300.0", "density_kg_m3 = -1.0")),
        "net.density_kg_m3 = -1: must be > 0 kg/m^3"
    );
    assert_eq!(
        err(&set("damping_ratio = 0.25", "damping_ratio = -0.1")),
        "net.damping_ratio = -0.1: must be >= 0"
    );
}

#[test]
fn both_damping_ratio_and_coefficient_is_refused() {
    let msg = err(&set(
        "damping_ratio = 0.3",
        "damping_ratio = 0.3\ndamping_n_s_m = 1.0",
    ));
    assert_eq!(
        msg,
        "tether: give either damping_ratio or damping_n_s_m, not both"
    );
}

#[test]
fn neither_damping_ratio_nor_coefficient_is_refused() {
    let msg = err(&set("damping_ratio = 0.25\n", ""));
    assert_eq!(
        msg,
        "net: missing damping: give damping_ratio or damping_n_s_m"
    );
}

#[test]
fn tether_damping_keys_exclude_each_other_and_one_is_needed() {
    let two = err(&set(
        "damping_ratio = 0.3",
        "segment_damping_ratio = 0.3\nsegment_damping_n_s_m = 1.0",
    ));
    assert_eq!(
        two,
        "tether: give either segment_damping_ratio or segment_damping_n_s_m, not both"
    );
    let three = err(&set(
        "damping_ratio = 0.3",
        "damping_ratio = 0.3\ndamping_n_s_m = 1.0\nsegment_damping_ratio = 0.3",
    ));
    assert!(three.starts_with("tether: give one damping key of damping_ratio, damping_n_s_m, segment_damping_ratio or segment_damping_n_s_m"), "{three}");
    let none = err(&set("damping_ratio = 0.3\n", ""));
    assert_eq!(
        none,
        "tether: missing damping: give damping_ratio, damping_n_s_m, segment_damping_ratio or segment_damping_n_s_m"
    );
    let negative = err(&set("damping_ratio = 0.3", "segment_damping_ratio = -0.5"));
    assert_eq!(
        negative,
        "tether.segment_damping_ratio = -0.5: must be >= 0"
    );
}

#[test]
fn negative_damping_coefficient_is_refused() {
    let msg = err(&set("damping_ratio = 0.3", "damping_n_s_m = -2.0"));
    assert_eq!(msg, "tether.damping_n_s_m = -2: must be >= 0 N s/m");
}

// --- 3-D nets (conical, pyramidal) ----------------------------------------

/// BASE with a conical net: 0.4 m mouth, 2 rings of 4 knots and the apex
/// (9 knots, as the planar BASE, so the bullets' nodes stay in range).
fn cone(extra: &str) -> String {
    set(
        "topology = \"planar\"",
        &format!("topology = \"conical\"\nrings = 2\nmeridians = 4\n{extra}"),
    )
}

#[test]
fn conical_base_builds() {
    let m = build(&cone("")).expect("the conical BASE is valid");
    assert_eq!(m.roles.net_points.len(), 9);
    assert_eq!(m.roles.net_side, 0, "a 3-D net has no side");
}

#[test]
fn conical_net_without_rings_names_the_missing_key() {
    let text = set_in(&cone(""), "rings = 2\n", "");
    assert_eq!(err(&text), "net: missing key `rings` (topology conical)");
    let text = set_in(&cone(""), "meridians = 4\n", "");
    assert_eq!(
        err(&text),
        "net: missing key `meridians` (topology conical)"
    );
}

#[test]
fn shell_keys_on_a_planar_net_are_refused() {
    let text = set("topology = \"planar\"", "topology = \"planar\"\nrings = 2");
    assert_eq!(err(&text), "net.rings: is not a key of topology planar");
    let text = set(
        "topology = \"planar\"",
        "topology = \"pyramidal\"\nrings = 2\nmeridians = 4",
    );
    assert_eq!(
        err(&text),
        "net.meridians: is not a key of topology pyramidal"
    );
}

#[test]
fn ring_and_meridian_counts_out_of_range_are_refused() {
    assert_eq!(
        err(&set_in(&cone(""), "meridians = 4", "meridians = 2")),
        "net.meridians = 2: must be in 3..=4000"
    );
    assert_eq!(
        err(&set_in(&cone(""), "rings = 2", "rings = 0")),
        "net.rings = 0: must be in 1..=1000"
    );
    assert_eq!(
        err(&set_in(&cone(""), "meridians = 4", "meridians = 4001")),
        "net.meridians = 4001: must be in 3..=4000"
    );
}

#[test]
fn huge_3d_net_is_capped() {
    let text = set_in(
        &set_in(&cone(""), "meridians = 4", "meridians = 4000"),
        "rings = 2",
        "rings = 1000",
    );
    assert_eq!(
        err(&text),
        "net.rings = 1000: 1000 rings of 4000 knots and the apex make 4000001 knots; at most 1002001"
    );
}

#[test]
fn slant_not_beyond_the_mouth_is_refused() {
    // 1 ring of 0.2 m: the slant equals the 0.2 m radius, no depth
    assert_has(
        &err(&set_in(&cone(""), "rings = 2", "rings = 1")),
        &[
            "net.rings = 1: the slant net.rings * net.mesh_m = 0.2 m",
            "must exceed the mouth's radius 0.2 m",
        ],
    );
}

#[test]
fn diagonals_on_a_3d_net_are_refused() {
    assert_eq!(
        err(&cone("diagonals = true")),
        "net.diagonals = true: only a planar net has cell diagonals, not a conical one"
    );
}

#[test]
fn pyramid_mouth_edge_must_hold_whole_cells() {
    let text = set(
        "topology = \"planar\"",
        "topology = \"pyramidal\"\nrings = 2",
    );
    let text = set_in(&text, "mesh_m = 0.2", "mesh_m = 0.3");
    assert_has(
        &err(&text),
        &[
            "net.mesh_m = 0.3: net.size_m / net.mesh_m = 1.333",
            "must be an integer >= 1 (cells per mouth edge)",
        ],
    );
}

#[test]
fn cone_closing_min_segment_names_the_mouth_chord() {
    // mouth chord 0.4 sin(pi / 4) = 0.2828 m
    let text = format!(
        "{}\n[net.closing]\ndiameter_m = 0.001\nmin_segment_m = 0.3\n",
        cone("")
    );
    assert_has(
        &err(&text),
        &[
            "net.closing.min_segment_m = 0.3: must be <= the mouth chord net.size_m * sin(pi / net.meridians) = 0.28284",
        ],
    );
}

// --- bullets --------------------------------------------------------------

#[test]
fn bullet_node_out_of_range_is_refused() {
    assert_eq!(
        err(&set("node = 8", "node = 9")),
        "bullet[3].node = 9: net knot index out of range: the net has 9 knots (0..=8)"
    );
}

#[test]
fn huge_bullet_node_is_refused_without_overflow() {
    let msg = err(&set("node = 8", "node = 9223372036854775807"));
    assert_has(
        &msg,
        &["bullet[3].node = 9223372036854775807: net knot index out of range"],
    );
}

#[test]
fn duplicate_bullet_knot_is_refused() {
    assert_eq!(
        err(&set("node = 8", "node = 0")),
        "bullet[3].node = 0: knot already held by bullet[0]"
    );
}

#[test]
fn bullet_mass_must_be_positive_and_finite() {
    assert_eq!(
        err(&set("mass_kg = 0.071", "mass_kg = 0.0")),
        "bullet[1].mass_kg = 0: must be > 0 kg"
    );
    assert_eq!(
        err(&set("mass_kg = 0.071", "mass_kg = nan")),
        "bullet[1].mass_kg = NaN: must be a finite number"
    );
}

#[test]
fn bullet_divergence_outside_range_is_refused() {
    assert_eq!(
        err(&set("divergence_deg = 33.0", "divergence_deg = 90.0")),
        "bullet[3].divergence_deg = 90: must be in [0, 90) deg"
    );
    assert_eq!(
        err(&set("divergence_deg = 33.0", "divergence_deg = -1.0")),
        "bullet[3].divergence_deg = -1: must be in [0, 90) deg"
    );
}

#[test]
fn negative_bullet_speed_is_refused() {
    assert_eq!(
        err(&set("speed_m_s = 2.2", "speed_m_s = -2.2")),
        "bullet[2].speed_m_s = -2.2: must be >= 0 m/s"
    );
}

#[test]
fn bullet_inertia_is_validated() {
    let msg = err(&set(
        "inertia_kg_m2 = [2.2e-5, 2.2e-5, 1.2e-5]",
        "inertia_kg_m2 = [2.2e-5, 0.0, 1.2e-5]",
    ));
    assert_has(
        &msg,
        &[
            "bullet[2].inertia_kg_m2 = [2.2e-5, 0.0, 1.2e-5]",
            "must be positive definite",
        ],
    );
}

#[test]
fn bullets_without_a_net_are_refused() {
    let text = set_in(&without(BASE, "net"), "to = \"net\"", "to = \"target\"");
    assert_eq!(
        err(&text),
        "bullet: bullets hold net knots, but the scene has no [net]"
    );
}

// --- rigid bodies ---------------------------------------------------------

#[test]
fn zero_or_negative_body_mass_is_refused() {
    assert_eq!(
        err(&set("mass_kg = 100.0", "mass_kg = 0.0")),
        "chaser.mass_kg = 0: must be > 0 kg"
    );
    assert_eq!(
        err(&set("mass_kg = 80.0", "mass_kg = -80.0")),
        "target.mass_kg = -80: must be > 0 kg"
    );
}

#[test]
fn non_positive_definite_inertia_is_refused() {
    let msg = err(&set(
        "inertia_kg_m2 = [10.0, 12.0, 14.0]",
        "inertia_kg_m2 = [10.0, -12.0, 14.0]",
    ));
    assert_eq!(
        msg,
        "chaser.inertia_kg_m2 = [10.0, -12.0, 14.0]: must be positive definite"
    );
}

#[test]
fn asymmetric_inertia_is_refused() {
    let msg = err(&set(
        "[0.1, 3.0, 0.0], [0.0, 0.0, 3.0]]",
        "[0.2, 3.0, 0.0], [0.0, 0.0, 3.0]]",
    ));
    assert_has(
        &msg,
        &[
            "target.inertia_kg_m2 = [[3.0, 0.1, 0.0], [0.2, 3.0, 0.0], [0.0, 0.0, 3.0]]: must be symmetric",
            "must be symmetric",
        ],
    );
}

#[test]
fn indefinite_full_inertia_is_refused() {
    // symmetric, positive diagonal, but eigenvalues 3 +- 4: one negative
    let msg = err(&set(
        "[[3.0, 0.1, 0.0], [0.1, 3.0, 0.0]",
        "[[3.0, 4.0, 0.0], [4.0, 3.0, 0.0]",
    ));
    assert_has(&msg, &["target.inertia_kg_m2", "must be positive definite"]);
}

#[test]
fn inertia_without_finite_inverse_is_refused() {
    let msg = err(&set(
        "inertia_kg_m2 = [10.0, 12.0, 14.0]",
        "inertia_kg_m2 = [1e-310, 1e-310, 1e-310]",
    ));
    assert_has(&msg, &["chaser.inertia_kg_m2", "has no finite inverse"]);
}

#[test]
fn non_unit_quaternion_is_refused() {
    assert_eq!(
        err(&set(
            "q_frame_to_body = [0.0, 0.0, 0.0, 1.0]",
            "q_frame_to_body = [0.0, 0.0, 0.0, 2.0]"
        )),
        "chaser.initial.q_frame_to_body = [0.0, 0.0, 0.0, 2.0]: must be a unit quaternion [x, y, z, w] (norm is 2)"
    );
}

#[test]
fn body_size_must_be_positive() {
    assert_eq!(
        err(&set("size_m = [0.5, 0.5, 0.5]", "size_m = [0.5, 0.0, 0.5]")),
        "target.size_m[1] = 0: must be > 0 m"
    );
}

#[test]
fn zero_thrust_axis_is_refused() {
    assert_eq!(
        err(&set(
            "thrust_axis_body = [0.0, -1.0, 0.0]",
            "thrust_axis_body = [0.0, 0.0, 0.0]"
        )),
        "chaser.thrust_axis_body = [0.0, 0.0, 0.0]: must be a non-zero direction"
    );
}

#[test]
fn target_with_a_thrust_axis_is_refused() {
    let msg = err(&set(
        "size_m = [0.5, 0.5, 0.5]",
        "size_m = [0.5, 0.5, 0.5]\nthrust_axis_body = [1.0, 0.0, 0.0]",
    ));
    assert_eq!(
        msg,
        "target.thrust_axis_body: only the chaser has a thrust axis"
    );
}

// --- non-finite numbers (TOML has nan and inf literals) ---------------------

#[test]
fn nan_scalar_is_refused() {
    assert_eq!(
        err(&set("length_m = 2.0", "length_m = nan")),
        "tether.length_m = NaN: must be a finite number"
    );
}

#[test]
fn inf_vector_component_is_refused() {
    assert_eq!(
        err(&set(
            "center_m = [0.0, 1.0, 0.0]",
            "center_m = [0.0, inf, 0.0]"
        )),
        "net.initial.center_m[1] = inf: must be a finite number"
    );
}

#[test]
fn negative_inf_angle_is_refused() {
    assert_eq!(
        err(&set("i_deg = 51.6", "i_deg = -inf")),
        "orbit.elements.i_deg = -inf: must be a finite number"
    );
}

#[test]
fn nan_in_full_inertia_is_refused() {
    assert_eq!(
        err(&set(
            "[0.1, 3.0, 0.0], [0.0, 0.0, 3.0]]",
            "[0.1, 3.0, 0.0], [0.0, 0.0, nan]]"
        )),
        "target.inertia_kg_m2[2][2] = NaN: must be a finite number"
    );
}

#[test]
fn nan_in_quaternion_and_rates_is_refused() {
    assert_eq!(
        err(&set(
            "q_frame_to_body = [0.0, 0.0, 0.0, 1.0]",
            "q_frame_to_body = [0.0, nan, 0.0, 1.0]"
        )),
        "chaser.initial.q_frame_to_body[1] = NaN: must be a finite number"
    );
    assert_eq!(
        err(&set(
            "omega_body_deg_s = [1.0, -5.0, 1.0]",
            "omega_body_deg_s = [1.0, -inf, 1.0]"
        )),
        "target.initial.omega_body_deg_s[1] = -inf: must be a finite number"
    );
}

#[test]
fn overflowing_derived_stiffness_is_refused() {
    let text = set_in(
        &set("youngs_modulus_pa = 25e9", "youngs_modulus_pa = 1e308"),
        "\ndiameter_m = 0.002",
        "\ndiameter_m = 10.0",
    );
    let msg = err(&text);
    assert_has(
        &msg,
        &[
            "tether: segment 0 gets l0 = 0.5 m, k = inf N/m",
            "must be finite and > 0",
        ],
    );
}

#[test]
fn huge_position_is_refused_when_it_overflows_the_state() {
    // each component is finite; rotated from LVLH to ECI one exceeds f64::MAX
    let msg = err(&set(
        "r_m = [0.0, 4.0, 0.0]",
        "r_m = [1.7e308, 1.7e308, 1.7e308]",
    ));
    assert_has(
        &msg,
        &["scene = initial state entry", "too large to represent"],
    );
}

// --- tether ---------------------------------------------------------------

#[test]
fn tether_segments_zero_or_huge_are_refused() {
    assert_eq!(
        err(&set("segments = 4", "segments = 0")),
        "tether.segments = 0: must be in 1..=100000"
    );
    assert_eq!(
        err(&set("segments = 4", "segments = 100001")),
        "tether.segments = 100001: must be in 1..=100000"
    );
}

#[test]
fn tether_at_the_segment_cap_builds() {
    let m = build(&set("segments = 4", "segments = 100000")).expect("the cap itself is allowed");
    assert_eq!(m.roles.tether.len(), 100_000);
}

#[test]
fn tether_to_a_missing_body_is_refused() {
    let text = set_in(&without(BASE, "target"), "to = \"net\"", "to = \"target\"");
    assert_eq!(
        err(&text),
        "tether.to = \"target\": the scene has no [target]"
    );
    let text = set_in(
        &without(BASE, "chaser"),
        "from = \"chaser\"",
        "from = \"chaser\"",
    );
    assert_eq!(
        err(&text),
        "tether.from = \"chaser\": the scene has no [chaser]"
    );
}

#[test]
fn tether_to_a_missing_net_is_refused() {
    let text = without(&without(BASE, "net"), "bullet");
    assert_eq!(err(&text), "tether.to = \"net\": the scene has no [net]");
}

#[test]
fn tether_from_equal_to_is_refused() {
    assert_eq!(
        err(&set("from = \"chaser\"", "from = \"net\"")),
        "tether.to = \"net\": must differ from tether.from"
    );
}

#[test]
fn tether_ends_farther_apart_than_its_length_are_refused() {
    // chaser front face at y = 0.5 m, target centre at y = 4 m: 3.5 m > 2 m
    let msg = err(&set("to = \"net\"", "to = \"target\""));
    assert_has(
        &msg,
        &[
            "tether.length_m = 2: the tether ends start 3.5",
            "must not start stretched",
        ],
    );
}

#[test]
fn tether_geometry_is_validated() {
    assert_eq!(
        err(&set("length_m = 2.0", "length_m = 0.0")),
        "tether.length_m = 0: must be > 0 m"
    );
    assert_eq!(
        err(&set("\ndiameter_m = 0.002", "\ndiameter_m = -0.002")),
        "tether.diameter_m = -0.002: must be > 0 m"
    );
}

// --- orbit and effects ----------------------------------------------------

#[test]
fn eccentricity_of_one_or_more_is_refused() {
    assert_eq!(
        err(&set("e = 0.001", "e = 1.0")),
        "orbit.elements.e = 1: must be in [0, 1) (closed orbit)"
    );
    assert_eq!(
        err(&set("e = 0.001", "e = -0.1")),
        "orbit.elements.e = -0.1: must be in [0, 1) (closed orbit)"
    );
}

#[test]
fn perigee_inside_the_earth_is_refused() {
    let msg = err(&set("e = 0.001", "e = 0.1"));
    assert_has(
        &msg,
        &[
            "orbit.elements.a_m = 7000000: perigee radius 63",
            "inside the Earth (R_E = 6378137 m)",
        ],
    );
}

#[test]
fn both_elements_and_state_eci_are_refused() {
    let msg = err(&set(
        "i_deg = 51.6",
        "i_deg = 51.6\n[orbit.state_eci]\nr_m = [7e6, 0.0, 0.0]\nv_m_s = [0.0, 7546.0, 0.0]",
    ));
    assert_eq!(msg, "orbit: give either elements or state_eci, not both");
}

#[test]
fn neither_elements_nor_state_eci_is_refused() {
    let text = set(
        "[orbit.elements]\na_m = 7000000.0\ne = 0.001\ni_deg = 51.6\n",
        "",
    );
    assert_eq!(err(&text), "orbit: missing elements or state_eci");
}

fn with_state_eci(r: &str, v: &str) -> String {
    set(
        "[orbit.elements]\na_m = 7000000.0\ne = 0.001\ni_deg = 51.6\n",
        &format!("[orbit.state_eci]\nr_m = {r}\nv_m_s = {v}\n"),
    )
}

#[test]
fn state_eci_circular_orbit_builds() {
    // circular speed sqrt(mu / r) at 7000 km is 7546 m/s
    build(&with_state_eci("[7e6, 0.0, 0.0]", "[0.0, 7546.0, 0.0]"))
        .expect("a circular LEO state is valid");
}

#[test]
fn state_eci_inside_the_earth_is_refused() {
    let msg = err(&with_state_eci("[6e6, 0.0, 0.0]", "[0.0, 7546.0, 0.0]"));
    assert_eq!(
        msg,
        "orbit.state_eci.r_m = [6000000.0, 0.0, 0.0]: must be outside the Earth"
    );
}

#[test]
fn state_eci_velocity_parallel_to_position_is_refused() {
    let msg = err(&with_state_eci("[7e6, 0.0, 0.0]", "[100.0, 0.0, 0.0]"));
    assert_eq!(
        msg,
        "orbit.state_eci.v_m_s = [100.0, 0.0, 0.0]: must not be parallel to r_m"
    );
}

#[test]
fn state_eci_open_orbit_is_refused() {
    // escape speed sqrt(2 mu / r) at 7000 km is 10672 m/s
    let msg = err(&with_state_eci("[7e6, 0.0, 0.0]", "[0.0, 11000.0, 0.0]"));
    assert_has(
        &msg,
        &[
            "orbit.state_eci.v_m_s = [0.0, 11000.0, 0.0]: gives an open orbit",
            "escape speed 10671.",
        ],
    );
}

#[test]
fn state_eci_perigee_inside_the_earth_is_refused() {
    // at apogee 7000 km with half the circular speed the perigee is far below the surface
    let msg = err(&with_state_eci("[7e6, 0.0, 0.0]", "[0.0, 3773.0, 0.0]"));
    assert_has(
        &msg,
        &[
            "orbit.state_eci = r_m = [7000000.0, 0.0, 0.0], v_m_s = [0.0, 3773.0, 0.0]",
            "inside the Earth",
        ],
    );
}

#[test]
fn gravity_without_orbit_is_refused() {
    let msg = err(&without(BASE, "orbit"));
    assert_eq!(
        msg,
        "effects = \"gravity\": needs an [orbit] table (free-space scenes have no gravity)"
    );
}

#[test]
fn j2_or_gravity_gradient_without_gravity_is_refused() {
    let e = "effects = [\"gravity\", \"j2\", \"gravity_gradient\"]";
    assert_eq!(
        err(&set(e, "effects = [\"j2\"]")),
        "effects = \"j2\": needs \"gravity\" in effects too"
    );
    assert_eq!(
        err(&set(e, "effects = [\"gravity_gradient\"]")),
        "effects = \"gravity_gradient\": needs \"gravity\" in effects too"
    );
}

#[test]
fn effect_listed_twice_is_refused() {
    let e = "effects = [\"gravity\", \"j2\", \"gravity_gradient\"]";
    assert_eq!(
        err(&set(e, "effects = [\"gravity\", \"j2\", \"gravity\"]")),
        "effects[2] = \"gravity\": listed twice"
    );
}

#[test]
fn recenter_distance_must_be_positive() {
    assert_eq!(
        err(&set(
            "recenter_distance_m = 10000.0",
            "recenter_distance_m = 0.0"
        )),
        "orbit.recenter_distance_m = 0: must be > 0 m"
    );
}

#[test]
fn empty_scene_is_refused() {
    assert_eq!(
        err("name = \"empty\"\n"),
        "scene: nothing to simulate: no body, tether or net"
    );
}

// --- integrator -----------------------------------------------------------

#[test]
fn integrator_settings_out_of_range_are_refused() {
    assert_eq!(
        err(&set("step_s = 1e-4", "step_s = 0.0")),
        "integrator.step_s = 0: must be in [1e-9, 1000] s"
    );
    assert_eq!(
        err(&set("step_s = 1e-4", "step_s = 1e-12")),
        "integrator.step_s = 0.000000000001: must be in [1e-9, 1000] s"
    );
    assert_eq!(
        err(&set("step_s = 1e-4", "step_s = inf")),
        "integrator.step_s = inf: must be a finite number"
    );
    let with = |line: &str| set("method = \"rk4\"", &format!("method = \"rk4\"\n{line}"));
    assert_eq!(
        err(&with("rtol = 1.0")),
        "integrator.rtol = 1: must be in [1e-14, 1)"
    );
    assert_eq!(
        err(&with("rtol = 0.0")),
        "integrator.rtol = 0: must be in [1e-14, 1)"
    );
    assert_eq!(
        err(&with("atol_m = -1.0")),
        "integrator.atol_m = -1: must be in [1e-15, 1e6] m"
    );
    assert_eq!(
        err(&with("safety = 0.0")),
        "integrator.safety = 0: must be in [0.001, 1]"
    );
    assert_eq!(
        err(&with("safety = 1.5")),
        "integrator.safety = 1.5: must be in [0.001, 1]"
    );
    assert_eq!(
        err(&with("safety = nan")),
        "integrator.safety = NaN: must be a finite number"
    );
    assert_eq!(
        err(&with("slow_step_s = -0.01")),
        "integrator.slow_step_s = -0.01: must be in [0, 1] s (0: the slow forces at every substep)"
    );
    assert_eq!(
        err(&with("slow_step_s = 2.0")),
        "integrator.slow_step_s = 2: must be in [0, 1] s (0: the slow forces at every substep)"
    );
}

#[test]
fn fixed_step_without_step_is_refused() {
    let text = set("step_s = 1e-4", "fixed_step = true");
    assert_eq!(
        err(&text),
        "integrator.fixed_step: fixed_step = true needs integrator.step_s"
    );
}

#[test]
fn unknown_integrator_method_lists_the_choices() {
    let msg = err(&set("method = \"rk4\"", "method = \"euler\""));
    assert_has(
        &msg,
        &[
            "integrator.method",
            "unknown variant `euler`",
            "`verlet`, `rk4`, `dopri5`, `implicit`",
        ],
    );
}

// --- loading --------------------------------------------------------------

#[test]
fn unknown_preset_lists_the_presets() {
    let e = scene::load("nosuch", None).unwrap_err().to_string();
    assert_eq!(
        e,
        "scene = \"nosuch\": expected a preset (deploy, tug, iod, iod_fixed_point, deorbit, envisat, envisat_conical) or a path to a .toml file"
    );
}

#[test]
fn unreadable_file_names_the_path() {
    let e = scene::load("/nonexistent/dir/scene.toml", None)
        .unwrap_err()
        .to_string();
    assert_has(
        &e,
        &[
            "scene = /nonexistent/dir/scene.toml: cannot read the scene file:",
            "No such file",
        ],
    );
}

#[test]
fn file_that_is_not_utf8_is_unreadable() {
    let dir = std::env::temp_dir().join(format!("tethernet-scene-utf8-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("binary.toml");
    std::fs::write(&path, [b'n', 0xff, 0xfe]).unwrap();
    let e = scene::load(path.to_str().unwrap(), None)
        .unwrap_err()
        .to_string();
    std::fs::remove_dir_all(&dir).ok();
    assert_has(
        &e,
        &[
            &format!("scene = {}: cannot read the scene file:", path.display()),
            "UTF-8",
        ],
    );
}

#[test]
fn file_errors_name_the_file_for_root_level_problems() {
    let dir = std::env::temp_dir().join(format!("tethernet-scene-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, "description = \"no name\"\n").unwrap();
    let e = scene::load("bad.toml", Some(&dir)).unwrap_err().to_string();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(
        e,
        format!(
            "{}: missing field `name` (line 1, column 1)",
            path.display()
        )
    );
}

// --- overrides ------------------------------------------------------------

#[test]
fn tether_override_without_a_tether_is_refused() {
    let mut s = scene::parse(&without(BASE, "tether"), "inline").unwrap();
    let o = Overrides {
        tether_segments: Some(8),
        ..Default::default()
    };
    assert_eq!(
        o.apply(&mut s).unwrap_err().to_string(),
        "tether: scene `base` has no tether to override"
    );
}

#[test]
fn net_override_without_a_net_is_refused() {
    let text = set_in(
        &without(&without(BASE, "net"), "bullet"),
        "to = \"net\"",
        "to = \"target\"",
    );
    let mut s = scene::parse(&text, "inline").unwrap();
    let o = Overrides {
        net_damping_ratio: Some(0.1),
        ..Default::default()
    };
    assert_eq!(
        o.apply(&mut s).unwrap_err().to_string(),
        "net: scene `base` has no net to override"
    );
}

#[test]
fn overridden_values_are_validated_like_scene_values() {
    let mut s = scene::parse(BASE, "inline").unwrap();
    let o = Overrides {
        tether_segments: Some(0),
        ..Default::default()
    };
    o.apply(&mut s).unwrap();
    assert_eq!(
        Model::build(&s).unwrap_err().to_string(),
        "tether.segments = 0: must be in 1..=100000"
    );
    let mut s = scene::parse(BASE, "inline").unwrap();
    let o = Overrides {
        net_youngs_modulus_pa: Some(f64::NAN),
        ..Default::default()
    };
    o.apply(&mut s).unwrap();
    assert_eq!(
        Model::build(&s).unwrap_err().to_string(),
        "net.youngs_modulus_pa = NaN: must be a finite number"
    );
}

#[test]
fn damping_ratio_override_replaces_a_damping_coefficient() {
    let mut s = scene::parse(&set("damping_ratio = 0.3", "damping_n_s_m = 2.0"), "inline").unwrap();
    let o = Overrides {
        tether_damping_ratio: Some(0.5),
        ..Default::default()
    };
    o.apply(&mut s).unwrap();
    Model::build(&s).expect("the override leaves exactly one damping key");
}

// --- robustness: random mutations never panic ------------------------------

/// Numerical Recipes LCG; deterministic, no dependency.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Byte ranges of numbers (integer or float literals) in `text`, outside comments.
fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let mut spans = vec![];
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        let b = code.as_bytes();
        let mut i = 0;
        while i < b.len() {
            let starts = (b[i].is_ascii_digit() || b[i] == b'-')
                && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'));
            if starts && b[i..].iter().take(2).any(|c| c.is_ascii_digit()) {
                let mut j = i + 1;
                while j < b.len() && (b[j].is_ascii_alphanumeric() || b"._-+".contains(&b[j])) {
                    j += 1;
                }
                spans.push((offset + i, offset + j));
                i = j;
            } else {
                i += 1;
            }
        }
        offset += line.len();
    }
    spans
}

#[test]
fn random_preset_mutations_never_panic() {
    let mut rng = Lcg(0x7e7e_2016);
    let replacements = [
        "-1",
        "0",
        "nan",
        "1e300",
        "-inf",
        "1e-320",
        "3",
        "9223372036854775807",
    ];
    let sources: Vec<&str> = scene::PRESETS
        .iter()
        .map(|(_, t)| *t)
        .chain([BASE])
        .collect();
    let (mut built, mut refused) = (0, 0);
    // `make fuzz` runs many more ($TETHERNET_FUZZ_ROUNDS)
    let rounds = std::env::var("TETHERNET_FUZZ_ROUNDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(600);
    for round in 0..rounds {
        let src = sources[round % sources.len()];
        let mut text = src.to_string();
        for _ in 0..1 + rng.below(2) {
            if rng.below(4) == 0 {
                let lines: Vec<&str> = text.lines().collect();
                let k = rng.below(lines.len());
                text = lines
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != k)
                    .map(|(_, l)| *l)
                    .collect::<Vec<_>>()
                    .join("\n");
            } else {
                let spans = number_spans(&text);
                let (a, b) = spans[rng.below(spans.len())];
                let r = replacements[rng.below(replacements.len())];
                text = format!("{}{}{}", &text[..a], r, &text[b..]);
            }
        }
        // the whole build a host sees (model, state, workspace, integrator);
        // a panic fails the test with the mutated text in the message
        let result = std::panic::catch_unwind(|| {
            let scene = scene::parse(&text, "mutated")?;
            Simulation::new(&scene).map(|_| ())
        });
        match result {
            Ok(Ok(())) => built += 1,
            Ok(Err(e)) => {
                assert!(
                    !e.path.is_empty() && !e.expected.is_empty(),
                    "empty error for:\n{text}"
                );
                refused += 1;
            }
            Err(_) => panic!("building panicked on mutation {round}:\n{text}"),
        }
    }
    eprintln!("{rounds} mutations: built {built}, refused {refused}");
    // the mutations must exercise both outcomes, or the test proves nothing
    assert!(
        refused > 100 && built > 20,
        "built {built}, refused {refused}"
    );
}

#[test]
fn body_contact_is_validated() {
    let e = "effects = [\"gravity\", \"j2\", \"gravity_gradient\"]";
    let on = "effects = [\"gravity\", \"body_contact\"]";
    assert!(
        build(&set(e, on)).is_ok(),
        "the effect with its defaults builds"
    );
    let table = |body: &str| format!("{on}\n[body_contact]\n{body}");
    assert_eq!(
        err(&format!("{BASE}\n[body_contact]\nstiffness_n_m1_5 = 1e6\n")),
        "body_contact: the [body_contact] table needs \"body_contact\" in effects"
    );
    assert_has(
        &err(&set(e, &table("stiffness_n_m1_5 = -1.0"))),
        &["body_contact.stiffness_n_m1_5", "-1", "> 0"],
    );
    assert_has(
        &err(&set(e, &table("hysteresis_alpha_s_m = nan"))),
        &["body_contact.hysteresis_alpha_s_m", "NaN"],
    );
    assert_has(
        &err(&set(e, &table("stiffnes_n_m1_5 = 1.0"))),
        &["stiffnes_n_m1_5", "unknown"],
    );
    let alone = without(&set(e, on), "target");
    assert_eq!(
        err(&alone),
        "effects = \"body_contact\": needs both a [chaser] and a [target]"
    );
}

#[test]
fn closing_winch_limits_are_validated() {
    let ring = "\n[net.closing]\ndiameter_m = 0.001\n[net.closing.winch]\n";
    assert!(
        build(&format!(
            "{BASE}{ring}max_speed_m_s = 0.4\nmax_tension_n = 2.0\ntime_constant_s = 0.1\n"
        ))
        .is_ok()
    );
    assert_has(
        &err(&format!("{BASE}{ring}max_speed_m_s = 0.0\n")),
        &["net.closing.winch.max_speed_m_s", "0", "> 0"],
    );
    assert_has(
        &err(&format!(
            "{BASE}{ring}max_speed_m_s = 0.4\nmax_tension_n = -1.0\n"
        )),
        &["net.closing.winch.max_tension_n", "-1"],
    );
    assert_has(
        &err(&format!(
            "{BASE}{ring}max_speed_m_s = 0.4\ntime_constant_s = nan\n"
        )),
        &["net.closing.winch.time_constant_s", "NaN"],
    );
    assert_has(
        &err(&format!("{BASE}{ring}max_tension_n = 2.0\n")),
        &["max_speed_m_s"],
    );
    assert_has(
        &err(&format!("{BASE}{ring}max_speed_m_s = 0.4\nstall = 1\n")),
        &["stall", "unknown"],
    );
}

/// A random TOML document over the scene's vocabulary (and some that is
/// not): tables, keys and values of every TOML type, valid or not.
fn random_toml(rng: &mut Lcg) -> String {
    const TABLES: [&str; 16] = [
        "chaser",
        "target",
        "tether",
        "net",
        "net.threads",
        "net.closing",
        "net.closing.winch",
        "net.initial",
        "orbit",
        "orbit.elements",
        "contact",
        "drag",
        "srp",
        "integrator",
        "body_contact",
        "nonsense",
    ];
    const KEYS: [&str; 24] = [
        "mass_kg",
        "inertia_kg_m2",
        "size_m",
        "length_m",
        "segments",
        "diameter_m",
        "youngs_modulus_pa",
        "density_kg_m3",
        "damping_ratio",
        "from",
        "to",
        "topology",
        "mesh_m",
        "a_m",
        "e",
        "method",
        "rtol",
        "stiffness_n_m1_5",
        "max_speed_m_s",
        "r_m",
        "effects",
        "name",
        "node",
        "bogus",
    ];
    const VALUES: [&str; 18] = [
        "1.0",
        "-1",
        "0",
        "nan",
        "inf",
        "1e300",
        "\"chaser\"",
        "\"net\"",
        "\"planar\"",
        "\"verlet\"",
        "true",
        "[]",
        "[1.0, 2.0]",
        "[1.0, 2.0, 3.0]",
        "[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]",
        "{ x = 1 }",
        "\"\"",
        "9223372036854775807",
    ];
    let mut text = String::new();
    if rng.below(3) > 0 {
        text.push_str("name = \"random\"\n");
    }
    if rng.below(2) == 0 {
        text.push_str("effects = [\"gravity\", \"contact\", \"drag\"]\n");
    }
    let mut seen = std::collections::HashSet::new();
    for _ in 0..rng.below(8) {
        let table = TABLES[rng.below(TABLES.len())];
        if rng.below(5) == 0 {
            text.push_str("[[bullet]]\n");
        } else if seen.insert(table) {
            text.push_str(&format!("[{table}]\n"));
        } else {
            continue;
        }
        let mut keys = std::collections::HashSet::new();
        for _ in 0..rng.below(6) {
            let key = KEYS[rng.below(KEYS.len())];
            if keys.insert(key) {
                text.push_str(&format!("{key} = {}\n", VALUES[rng.below(VALUES.len())]));
            }
        }
    }
    text
}

#[test]
fn random_toml_documents_never_panic_and_every_error_names_a_key() {
    let mut rng = Lcg(0x2016_0b5e);
    let rounds = std::env::var("TETHERNET_FUZZ_ROUNDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(500);
    let (mut parsed, mut refused) = (0, 0);
    let mut paths = std::collections::HashSet::new();
    for round in 0..rounds {
        let text = random_toml(&mut rng);
        let result = std::panic::catch_unwind(|| {
            let scene = scene::parse(&text, "random")?;
            Simulation::new(&scene).map(|_| ())
        });
        match result {
            Ok(Ok(())) => parsed += 1,
            Ok(Err(e)) => {
                assert!(
                    !e.path.is_empty() && !e.expected.is_empty(),
                    "empty error for:\n{text}"
                );
                paths.insert(e.path.clone());
                refused += 1;
            }
            Err(_) => panic!("building panicked on document {round}:\n{text}"),
        }
    }
    eprintln!(
        "{rounds} random documents: {parsed} built, {refused} refused at {} key paths",
        paths.len()
    );
    // the documents must reach many keys, not stop at the first line
    assert!(
        paths.len() > 20,
        "errors at {} key paths only: {paths:?}",
        paths.len()
    );
}

// --- assignments (`--set`, `scene.set`) -----------------------------------

fn with_sets(text: &str) -> Result<scene::Scene, SceneError> {
    let sets = scene::parse_assignments(text)?;
    scene::load_with("iod", None, &sets)
}

#[test]
fn assignments_change_the_scene_they_name() {
    let s = with_sets("net.mesh_m = 0.4; bullet[3].speed_m_s = 2.5; integrator.method = dopri5")
        .unwrap();
    let net = s.net.as_ref().unwrap();
    assert_eq!(net.mesh_m, 0.4);
    assert_eq!(s.bullet[3].speed_m_s, 2.5);
    assert_eq!(s.bullet[2].speed_m_s, 2.0);
    assert_eq!(s.integrator.method, tethernet::scene::Method::Dopri5);
    let e = Model::build(&s).unwrap_err().to_string();
    // 5 cells are a net now (issue 11): 6 x 6 knots, the preset's corner 110 is out
    assert_eq!(
        e,
        "bullet[2].node = 110: net knot index out of range: the net has 36 knots (0..=35)"
    );
    let s = with_sets(
        "net.mesh_m = 0.25; bullet[1].node = 8; bullet[2].node = 72; bullet[3].node = 80",
    );
    let (m, _) = Model::build(&s.unwrap()).unwrap();
    assert_eq!(
        m.roles.net_side, 9,
        "a 2 m net of 0.25 m mesh has 9 knots a side"
    );
}

#[test]
fn assigned_values_get_the_scene_files_checks_and_messages() {
    let e = with_sets("contact.friction_mu = -1.0").unwrap();
    assert_eq!(
        Model::build(&e).unwrap_err().to_string(),
        "contact.friction_mu = -1: must be >= 0"
    );
    let e = with_sets("net.mesh = 0.4").unwrap_err().to_string();
    assert!(e.starts_with("net.mesh: unknown field `mesh`"), "{e}");
    let e = with_sets("bullet[7].speed_m_s = 1.0")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bullet[7]") && e.contains("has 4 of them"),
        "{e}"
    );
    let e = with_sets("net.size_m = \"big\"").unwrap_err().to_string();
    assert!(
        e.starts_with("net.size_m: invalid type: string \"big\""),
        "{e}"
    );
}
