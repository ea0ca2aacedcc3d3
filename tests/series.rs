//! Pictures of a run (`tethernet::series`): a frame is the state seen from
//! the chaser, taking frames changes nothing, and the ParaView collection
//! stays a complete file after every frame.

mod common;

use tethernet::series::Frame;
use tethernet::series::vtk::{COLLECTION, Series};
use tethernet::sim::Simulation;

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt()
}

/// The IOD capture a little after impact: threads taut and slack, contacts.
fn iod_after_impact() -> (Simulation, Frame) {
    let mut sim = common::preset("iod", None);
    sim.advance_to(2.4).unwrap();
    let f = sim.frame();
    (sim, f)
}

#[test]
fn a_frame_agrees_with_the_outputs_and_the_model() {
    let (mut sim, f) = iod_after_impact();
    let o = sim.outputs();
    let m = sim.model();
    assert_eq!(f.r_m.len(), m.n_points());
    // bullets: their attachment points are the reported bullet positions
    for (k, &b) in m.roles.bullets.iter().enumerate() {
        let p = m.n_nodes() + m.attachments.iter().position(|a| a.body == b).unwrap();
        assert!(dist(f.r_m[p], o.bullet_r_lvlh_m[k]) < 1e-12, "bullet {k}");
    }
    // the target's box: centred on the reported relative position, edges of its size
    let t = m.roles.target.unwrap();
    let k = f.box_body.iter().position(|&b| b as usize == t).unwrap();
    let c = f.box_corners_m[k];
    let centre: Vec<f64> = (0..3)
        .map(|a| c.iter().map(|p| p[a]).sum::<f64>() / 8.0)
        .collect();
    assert!(dist([centre[0], centre[1], centre[2]], o.rel_r_lvlh_m) < 1e-12);
    let size = m.bodies[t].size_m;
    for (i, j, edge) in [
        (0, 1, size.x),
        (0, 3, size.y),
        (0, 4, size.z),
        (6, 7, size.x),
    ] {
        assert!((dist(c[i], c[j]) - edge).abs() < 1e-12, "edge {i}-{j}");
    }
    // threads: the largest net tension is the reported one; strain from the geometry
    let rig = sim.rigging();
    let mut net_max: f64 = 0.0;
    for s in 0..f.segments.len() {
        let [i, j] = f.segments[s];
        let l = dist(f.r_m[i as usize], f.r_m[j as usize]);
        assert!((f.strain[s] - (l / rig.segments.l0_m[s] - 1.0)).abs() < 1e-12);
        assert_eq!(f.slack[s] == 1, f.tension_n[s] == 0.0);
        if (1..=3).contains(&f.class[s]) {
            net_max = net_max.max(f.tension_n[s]);
        }
    }
    assert_eq!(net_max, o.net_tension_max_n);
    assert!(f.slack.contains(&1) && f.slack.contains(&0));
    // contacts: one per record, forces summing to the reported one
    assert_eq!(f.contact_r_m.len() as i32, o.contact_count);
    assert!(o.contact_count > 0, "the net touches the cube at 2.4 s");
    for a in 0..3 {
        let on_target: f64 = -f.contact_force_n.iter().map(|x| x[a]).sum::<f64>();
        assert!(
            (on_target - o.contact_force_n[a]).abs() < 1e-9 * (1.0 + o.contact_force_n[a].abs())
        );
    }
}

#[test]
fn taking_frames_changes_no_bit_of_the_run() {
    let run = |frames: bool| {
        let mut sim = common::preset("iod", None);
        for k in 1..=60 {
            sim.advance_to(k as f64 * 0.05).unwrap();
            if frames {
                sim.frame();
            }
        }
        sim.state()
            .y
            .iter()
            .map(|x| x.to_bits())
            .collect::<Vec<_>>()
    };
    assert_eq!(run(true), run(false));
}

#[test]
fn the_collection_is_complete_after_every_frame() {
    let dir = std::env::temp_dir().join(format!("tethernet-series-{}", std::process::id()));
    let (_, f) = iod_after_impact();
    let mut s = Series::create(&dir).unwrap();
    for k in 0..3 {
        let mut g = f.clone();
        g.t_s = 0.5 * k as f64;
        s.write(&g).unwrap();
        let pvd = std::fs::read_to_string(dir.join(COLLECTION)).unwrap();
        assert!(pvd.ends_with("</Collection>\n</VTKFile>\n"), "{pvd}");
        assert_eq!(pvd.matches("<DataSet ").count(), 3 * (k + 1));
        assert!(pvd.contains(&format!(
            "timestep=\"{}\" group=\"\" part=\"2\"",
            0.5 * k as f64
        )));
        let net = std::fs::read_to_string(dir.join(format!("net_{k:06}.vtu"))).unwrap();
        let head = format!(
            "NumberOfPoints=\"{}\" NumberOfCells=\"{}\"",
            f.r_m.len(),
            f.segments.len()
        );
        assert!(net.contains(&head));
    }
    // a new series in the same place replaces the collection
    let mut s = Series::create(&dir).unwrap();
    s.write(&f).unwrap();
    let pvd = std::fs::read_to_string(dir.join(COLLECTION)).unwrap();
    assert_eq!(pvd.matches("<DataSet ").count(), 3);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_unwritable_directory_is_an_error_naming_it() {
    let e = Series::create(std::path::Path::new("/proc/no/such/dir")).unwrap_err();
    assert!(e.starts_with("/proc/no/such/dir"), "{e}");
}
