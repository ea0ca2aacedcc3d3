//! The CSV columns of `tethernet run`: scalars of the outputs, bullet
//! positions and net knot positions, chosen by name.

use tethernet::math::number_text;
use tethernet::model::Model;
use tethernet::outputs::Outputs;
use tethernet::sim::Simulation;

type Get = fn(&Outputs) -> f64;

/// Scalar columns: name (with its unit) and how to read it.
const SCALARS: &[(&str, Get)] = &[
    ("tether_tension_n", |o| o.tether_tension_n),
    ("tether_tension_max_n", |o| o.tether_tension_max_n),
    ("net_tension_max_n", |o| o.net_tension_max_n),
    ("closing_tension_max_n", |o| o.closing_tension_max_n),
    ("rel_x_m", |o| o.rel_r_lvlh_m[0]),
    ("rel_y_m", |o| o.rel_r_lvlh_m[1]),
    ("rel_z_m", |o| o.rel_r_lvlh_m[2]),
    ("rel_distance_m", |o| o.rel_distance_m),
    ("target_wx_rad_s", |o| o.target_omega_body_rad_s[0]),
    ("target_wy_rad_s", |o| o.target_omega_body_rad_s[1]),
    ("target_wz_rad_s", |o| o.target_omega_body_rad_s[2]),
    ("target_h_tow_axial_n_m_s", |o| o.target_h_tow_axial_n_m_s),
    ("target_h_tow_cross_n_m_s", |o| o.target_h_tow_cross_n_m_s),
    ("contact_count", |o| f64::from(o.contact_count)),
    ("contact_fx_n", |o| o.contact_force_n[0]),
    ("contact_fy_n", |o| o.contact_force_n[1]),
    ("contact_fz_n", |o| o.contact_force_n[2]),
    ("chaser_mass_kg", |o| o.chaser_mass_kg),
    ("chaser_altitude_m", |o| o.chaser_altitude_m),
    ("body_distance_m", |o| o.body_distance_m),
    ("kinetic_j", |o| o.energy.kinetic_j),
    ("elastic_j", |o| o.energy.elastic_j),
    ("potential_j", |o| o.energy.potential_j),
    ("dissipated_j", |o| o.energy.dissipated_j),
    ("external_work_j", |o| o.energy.external_work_j),
];

/// The columns without `--columns`.
const DEFAULT: &[&str] = &[
    "time_s",
    "tether_tension_n",
    "tether_tension_max_n",
    "net_tension_max_n",
    "rel_x_m",
    "rel_y_m",
    "rel_z_m",
    "rel_distance_m",
    "target_wx_rad_s",
    "target_wy_rad_s",
    "target_wz_rad_s",
    "kinetic_j",
    "elastic_j",
    "dissipated_j",
    "external_work_j",
];

enum Column {
    Time,
    Scalar(&'static str, Get),
    /// Bullet index (0-based) and its name.
    Bullet(usize, String),
    /// A net knot's point index and its name.
    Knot(usize, String),
}

/// The chosen columns.
pub struct Columns(Vec<Column>);

/// Every name `--columns` takes, for messages and `--columns help`.
fn known(model: &Model) -> String {
    let mut names = vec!["time_s".to_string()];
    names.extend(SCALARS.iter().map(|(n, _)| n.to_string()));
    names.push(format!("bullet[1..={}]", model.roles.bullets.len()));
    names.push(format!(
        "knot[0..={}]",
        model.roles.net_points.len().saturating_sub(1)
    ));
    names.join(", ")
}

/// The columns named in `names` (empty: the default set).
pub fn select(names: &[String], model: &Model) -> Result<Columns, String> {
    if names.iter().any(|n| n == "help") {
        return Err(format!("--columns takes: {}", known(model)));
    }
    let names: Vec<&str> = if names.is_empty() {
        DEFAULT.to_vec()
    } else {
        names.iter().map(|s| s.trim()).collect()
    };
    let mut cols = vec![];
    for n in names {
        cols.push(
            column(n, model).ok_or_else(|| {
                format!("--columns {n}: unknown column; expected {}", known(model))
            })?,
        );
    }
    Ok(Columns(cols))
}

fn column(name: &str, model: &Model) -> Option<Column> {
    if name == "time_s" {
        return Some(Column::Time);
    }
    if let Some(&(n, get)) = SCALARS.iter().find(|(n, _)| *n == name) {
        return Some(Column::Scalar(n, get));
    }
    let index = |prefix: &str| -> Option<usize> {
        name.strip_prefix(prefix)?.strip_suffix(']')?.parse().ok()
    };
    if let Some(k) = index("bullet[") {
        return (1..=model.roles.bullets.len())
            .contains(&k)
            .then(|| Column::Bullet(k - 1, name.to_string()));
    }
    let i = index("knot[")?;
    let p = *model.roles.net_points.get(i)?;
    Some(Column::Knot(p as usize, name.to_string()))
}

impl Columns {
    /// The CSV header line.
    pub fn header(&self) -> String {
        let mut out = vec![];
        for c in &self.0 {
            match c {
                Column::Time => out.push("time_s".to_string()),
                Column::Scalar(n, _) => out.push(n.to_string()),
                Column::Bullet(_, n) | Column::Knot(_, n) => {
                    out.extend(["x_m", "y_m", "z_m"].map(|a| format!("{n}.{a}")));
                }
            }
        }
        out.join(",")
    }

    /// One row at the simulation's current time.
    pub fn row(&self, sim: &mut Simulation) -> String {
        let o = sim.outputs();
        let needs_frame = self.0.iter().any(|c| matches!(c, Column::Knot(..)));
        let frame = needs_frame.then(|| sim.frame());
        let mut values = vec![];
        for c in &self.0 {
            match c {
                Column::Time => values.push(sim.time()),
                Column::Scalar(_, get) => values.push(get(&o)),
                Column::Bullet(k, _) => values.extend(o.bullet_r_lvlh_m[*k]),
                Column::Knot(p, _) => values.extend(frame.as_ref().expect("taken").r_m[*p]),
            }
        }
        let text: Vec<String> = values.into_iter().map(number_text).collect();
        text.join(",")
    }
}
