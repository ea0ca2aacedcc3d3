//! Net generators: each returns a [`NetGeometry`] (knots in the deployed
//! shape, threads with their class and rest length, the mouth as an ordered
//! closed knot ring, the tether's knot, suggested bullet knots), in the
//! net's own coordinates (e1, e2, axis) with the shooting axis along +axis.
//!
//! - [`planar`]: a square mesh in the plane normal to the axis, centred on
//!   the origin; knot (row, col) is `row * side + col`.
//! - [`conical`], [`pyramidal`]: a shell of `rings` knot rings of
//!   `meridians` knots plus an apex; the mouth (ring 0) lies in the plane
//!   axis = 0, centred on the origin, the apex at axis = -depth (behind the
//!   mouth, toward the shooter). Knot (ring, meridian) is
//!   `ring * meridians + meridian`, the apex `rings * meridians`.

use crate::math::Vec3;
use crate::model::SegmentKind;

/// One thread: its two knots, its class and its rest length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thread {
    /// First knot.
    pub a: usize,
    /// Second knot.
    pub b: usize,
    /// Its class (diameter from `net.threads`).
    pub kind: SegmentKind,
    /// Rest length \[m\]: the knots' distance in the deployed shape.
    pub length_m: f64,
}

/// A generated net, deployed, in its own (e1, e2, axis) coordinates.
#[derive(Debug, Clone)]
pub struct NetGeometry {
    /// Knots a side of a planar net; 0 for the 3-D topologies.
    pub side: usize,
    /// Knots per label row: knot k is labelled (k / columns, k % columns).
    pub columns: usize,
    /// Knot positions, deployed, in (e1, e2, axis) coordinates \[m\].
    pub knots: Vec<Vec3>,
    /// The threads.
    pub threads: Vec<Thread>,
    /// The mouth: knots in ring order, closed (the last joins the first).
    pub mouth: Vec<usize>,
    /// Rest length of every mouth thread \[m\] (all equal).
    pub mouth_thread_m: f64,
    /// The knot `tether.to = "net"` (or `from`) attaches to.
    pub tether_knot: usize,
    /// Suggested bullet knots on the mouth, evenly spread.
    pub bullet_knots: Vec<usize>,
}

/// Square planar mesh with `side` >= 2 knots a side, spaced `mesh_m`.
///
/// Classes: the border lines are the perimeter; the medians are the line
/// at index side / 2 when the cell count side - 1 is even, else the two
/// lines side / 2 - 1 and side / 2 astride the centre (a border line stays
/// perimeter). The tether knot is (side / 2, side / 2): the centre knot for
/// an even cell count, else the central cell's corner at (+e1, +e2), on
/// both median pairs. Bullets: the four corners. With `diagonals`, both
/// diagonals of every cell follow the rows and columns, cell by cell;
/// those along the net's two main diagonals are medians, the rest other.
pub fn planar(side: usize, mesh_m: f64, diagonals: bool) -> NetGeometry {
    let half = (side - 1) as f64 / 2.0;
    let mid = side / 2;
    let mut knots = Vec::with_capacity(side * side);
    for r in 0..side {
        for c in 0..side {
            knots.push(Vec3::new(
                (c as f64 - half) * mesh_m,
                (r as f64 - half) * mesh_m,
                0.0,
            ));
        }
    }
    let median = |line: usize| line == mid || (side.is_multiple_of(2) && line + 1 == mid);
    let class = |line: usize| {
        if line == 0 || line == side - 1 {
            SegmentKind::NetPerimeter
        } else if median(line) {
            SegmentKind::NetMedian
        } else {
            SegmentKind::NetOther
        }
    };
    let thread = |a, b, kind| Thread {
        a,
        b,
        kind,
        length_m: mesh_m,
    };
    let mut threads = Vec::with_capacity(2 * side * (side - 1));
    for r in 0..side {
        for c in 0..side - 1 {
            threads.push(thread(r * side + c, r * side + c + 1, class(r)));
        }
    }
    for r in 0..side - 1 {
        for c in 0..side {
            threads.push(thread(r * side + c, (r + 1) * side + c, class(c)));
        }
    }
    if diagonals {
        add_diagonals(side, mesh_m, &mut threads);
    }
    let n = side;
    NetGeometry {
        side,
        columns: side,
        knots,
        threads,
        mouth: perimeter(side),
        mouth_thread_m: mesh_m,
        tether_knot: mid * side + mid,
        bullet_knots: vec![0, n - 1, n * (n - 1), n * n - 1],
    }
}

/// Both diagonals of every cell, mesh sqrt(2) long, cell by cell (row-major):
/// (r, c)-(r+1, c+1), then (r, c+1)-(r+1, c). They cross at the cell's
/// centre without a knot. Those along the net's two main diagonals are
/// medians (reinforcements to the tether's knot, paper 4.2), the rest other.
fn add_diagonals(side: usize, mesh_m: f64, threads: &mut Vec<Thread>) {
    let length_m = mesh_m * std::f64::consts::SQRT_2;
    let class = |main: bool| {
        if main {
            SegmentKind::NetMedian
        } else {
            SegmentKind::NetOther
        }
    };
    for r in 0..side - 1 {
        for c in 0..side - 1 {
            let (k, below) = (r * side + c, (r + 1) * side + c);
            for (a, b, main) in [(k, below + 1, r == c), (k + 1, below, r + c + 2 == side)] {
                threads.push(Thread {
                    a,
                    b,
                    kind: class(main),
                    length_m,
                });
            }
        }
    }
}

/// Perimeter knots of a `side` x `side` mesh in ring order: row 0, the
/// last column, the last row back, the first column back.
fn perimeter(side: usize) -> Vec<usize> {
    let n = side;
    let mut perimeter: Vec<usize> = (0..n).collect();
    perimeter.extend((1..n).map(|r| r * n + n - 1));
    perimeter.extend((0..n - 1).rev().map(|c| (n - 1) * n + c));
    perimeter.extend((1..n - 1).rev().map(|r| r * n));
    perimeter
}

/// Cone of mouth radius `mouth_radius_m` and `depth_m` (mouth plane to
/// apex), `rings` >= 1 rings of `meridians` >= 3 knots: meridian j at angle
/// 2 pi j / meridians from e1 toward e2, ring i at the fraction
/// 1 - i / rings of the way from the apex to the mouth, so each meridian
/// thread is slant / rings long (slant = sqrt(R^2 + depth^2)) and ring i's
/// threads are chords 2 r_i sin(pi / meridians). Bullets: 8 mouth knots
/// evenly spread from meridian 0 (the paper's conical net, Fig. 15b);
/// below 8 meridians, min(meridians, 4) of them.
pub fn conical(mouth_radius_m: f64, depth_m: f64, rings: usize, meridians: usize) -> NetGeometry {
    let step = std::f64::consts::TAU / meridians as f64;
    let mouth: Vec<Vec3> = (0..meridians)
        .map(|j| {
            let phi = step * j as f64;
            Vec3::new(mouth_radius_m * phi.cos(), mouth_radius_m * phi.sin(), 0.0)
        })
        .collect();
    shell(&mouth, depth_m, rings)
}

/// Square pyramid of mouth side `side_m` cut into `cells` >= 1 equal
/// threads per mouth edge, `depth_m` (mouth plane to apex) and `rings` >= 1
/// square rings of 4 cells knots: meridian j runs from the apex to the
/// mouth knot j, counted counter-clockwise (e1 toward e2) from the corner
/// (-side/2, -side/2) along +e1, so the corners are meridians 0, cells,
/// 2 cells, 3 cells. Ring i is the mouth scaled by 1 - i / rings toward
/// the apex. Bullets: the four corners, with the mid-edges between them
/// when `cells` is even.
pub fn pyramidal(side_m: f64, cells: usize, depth_m: f64, rings: usize) -> NetGeometry {
    let h = side_m / 2.0;
    let dl = side_m / cells as f64;
    // the four edges from their first corner, in ring order
    let corners = [
        (-h, -h, 1.0, 0.0),
        (h, -h, 0.0, 1.0),
        (h, h, -1.0, 0.0),
        (-h, h, 0.0, -1.0),
    ];
    let mut mouth = Vec::with_capacity(4 * cells);
    for (x0, y0, dx, dy) in corners {
        for k in 0..cells {
            let s = dl * k as f64;
            mouth.push(Vec3::new(x0 + dx * s, y0 + dy * s, 0.0));
        }
    }
    let mut geo = shell(&mouth, depth_m, rings);
    geo.bullet_knots = spread(4 * cells, if cells.is_multiple_of(2) { 8 } else { 4 });
    geo
}

/// Rings scaled from the `mouth` polygon toward the apex at (0, 0, -depth),
/// threads along the meridians (medians: they carry the tether's pull to
/// the mouth) and around the rings (the mouth's perimeter, the rest other).
fn shell(mouth: &[Vec3], depth_m: f64, rings: usize) -> NetGeometry {
    let m = mouth.len();
    let apex = Vec3::new(0.0, 0.0, -depth_m);
    let mut knots = Vec::with_capacity(rings * m + 1);
    for i in 0..rings {
        let f = i as f64 / rings as f64;
        knots.extend(mouth.iter().map(|p| p + (apex - p) * f));
    }
    knots.push(apex);
    let apex_k = rings * m;
    let mut threads = Vec::with_capacity(2 * rings * m);
    let mut add = |a: usize, b: usize, kind| {
        let length_m = (knots[b] - knots[a]).norm();
        threads.push(Thread {
            a,
            b,
            kind,
            length_m,
        });
    };
    for i in 0..rings {
        let kind = if i == 0 {
            SegmentKind::NetPerimeter
        } else {
            SegmentKind::NetOther
        };
        for j in 0..m {
            add(i * m + j, i * m + (j + 1) % m, kind);
        }
        for j in 0..m {
            let next = if i + 1 == rings {
                apex_k
            } else {
                (i + 1) * m + j
            };
            add(i * m + j, next, SegmentKind::NetMedian);
        }
    }
    let mouth_thread_m = (mouth[1 % m] - mouth[0]).norm();
    NetGeometry {
        side: 0,
        columns: m,
        knots,
        threads,
        mouth: (0..m).collect(),
        mouth_thread_m,
        tether_knot: apex_k,
        bullet_knots: spread(m, if m >= 8 { 8 } else { m.min(4) }),
    }
}

/// `count` mouth knots of `m` evenly spread from knot 0 (k m / count,
/// rounded down: exact when `count` divides `m`).
fn spread(m: usize, count: usize) -> Vec<usize> {
    (0..count).map(|k| k * m / count).collect()
}

/// Orthonormal in-plane axes (e1, e2) for a shooting axis `a` (unit), right-handed with `a`.
pub fn plane_axes(a: &Vec3) -> (Vec3, Vec3) {
    let abs = a.abs();
    let helper = if abs.x <= abs.y && abs.x <= abs.z {
        Vec3::x()
    } else if abs.y <= abs.z {
        Vec3::y()
    } else {
        Vec3::z()
    };
    let e1 = (helper - a * helper.dot(a)).normalize();
    (e1, a.cross(&e1))
}
