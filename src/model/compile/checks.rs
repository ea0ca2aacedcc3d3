//! Value checks shared by the build phases: finite, positive, unit
//! vectors, inertia, thread material; each error names the key.

use crate::math::{Mat3, Vec3, v3};
use crate::scene::{Inertia, Material, SceneError};

/// Every phase's result: a value or the error naming the key.
pub(super) type R<T> = Result<T, SceneError>;

pub(super) fn finite(path: &str, v: f64) -> R<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(SceneError::value(path, v, "must be a finite number"))
    }
}

pub(super) fn positive(path: &str, v: f64, unit: &str) -> R<f64> {
    finite(path, v)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(SceneError::value(
            path,
            v,
            format!("must be > 0 {unit}").trim_end().to_string(),
        ))
    }
}

pub(super) fn non_negative(path: &str, v: f64, unit: &str) -> R<f64> {
    finite(path, v)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(SceneError::value(
            path,
            v,
            format!("must be >= 0 {unit}").trim_end().to_string(),
        ))
    }
}

pub(super) fn finite3(path: &str, a: [f64; 3]) -> R<Vec3> {
    for (k, x) in a.iter().enumerate() {
        finite(&format!("{path}[{k}]"), *x)?;
    }
    Ok(v3(a))
}

/// A direction shorter than this is no direction (its normalisation is noise).
pub(super) const MIN_DIRECTION_NORM: f64 = 1e-12;

/// A quaternion this close to unit norm is a rotation (scene files round).
const UNIT_NORM_TOLERANCE: f64 = 1e-6;

/// Relative asymmetry tolerated in an inertia matrix (round-off of a transform).
const SYMMETRY_TOLERANCE: f64 = 1e-9;

/// A non-zero direction, normalised.
pub(super) fn unit3(path: &str, a: [f64; 3]) -> R<Vec3> {
    let v = finite3(path, a)?;
    v.try_normalize(MIN_DIRECTION_NORM)
        .ok_or_else(|| SceneError::value(path, format!("{a:?}"), "must be a non-zero direction"))
}

/// A scalar-last unit quaternion `[x, y, z, w]`, every component finite.
pub(super) fn unit_quaternion(path: &str, q: [f64; 4]) -> R<[f64; 4]> {
    for (k, x) in q.iter().enumerate() {
        finite(&format!("{path}[{k}]"), *x)?;
    }
    let qn = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    if (qn - 1.0).abs() > UNIT_NORM_TOLERANCE {
        return Err(SceneError::value(
            path,
            format!("{q:?}"),
            format!("must be a unit quaternion [x, y, z, w] (norm is {qn})"),
        ));
    }
    Ok(q)
}

/// Largest net: cells a side (1001 x 1001 knots, about 2 million threads);
/// also the most rings of a 3-D net and cells per pyramid mouth edge.
pub(super) const MAX_NET_CELLS: usize = 1000;
/// Most knots of a 3-D net (as many as the largest planar one).
pub(super) const MAX_NET_KNOTS: usize = (MAX_NET_CELLS + 1) * (MAX_NET_CELLS + 1);
/// Longest tether discretisation \[segments\].
pub(super) const MAX_TETHER_SEGMENTS: usize = 100_000;

/// A validated inertia matrix and its inverse (both finite).
pub(super) fn inertia(path: &str, i: &Inertia) -> R<(Mat3, Mat3)> {
    // as written in the scene: `[a, b, c]` or `[[..], [..], [..]]`
    let written = match i {
        Inertia::Diagonal(d) => format!("{d:?}"),
        Inertia::Full(m) => format!("{m:?}"),
    };
    let m = match i {
        Inertia::Diagonal(d) => Mat3::from_diagonal(&finite3(path, *d)?),
        Inertia::Full(rows) => {
            let mut m = Mat3::zeros();
            for (r, row) in rows.iter().enumerate() {
                for (c, x) in row.iter().enumerate() {
                    m[(r, c)] = finite(&format!("{path}[{r}][{c}]"), *x)?;
                }
            }
            m
        }
    };
    let scale = m.abs().max();
    if (m - m.transpose()).abs().max() > SYMMETRY_TOLERANCE * scale {
        return Err(SceneError::value(
            path,
            written.clone(),
            "must be symmetric",
        ));
    }
    if m.cholesky().is_none() {
        return Err(SceneError::value(
            path,
            written.clone(),
            "must be positive definite",
        ));
    }
    // extreme magnitudes (1e-310, 1e300) pass Cholesky but have no finite inverse
    match m.try_inverse() {
        Some(inv) if inv.iter().all(|x| x.is_finite()) => Ok((m, inv)),
        _ => Err(SceneError::value(
            path,
            written.clone(),
            "has no finite inverse: moments out of the representable range",
        )),
    }
}

pub(super) fn material(path: &str, m: &Material) -> R<()> {
    positive(
        &format!("{path}.youngs_modulus_pa"),
        m.youngs_modulus_pa,
        "Pa",
    )?;
    positive(&format!("{path}.density_kg_m3"), m.density_kg_m3, "kg/m^3")?;
    match (m.damping_ratio, m.damping_n_s_m) {
        (Some(_), Some(_)) => Err(SceneError::new(
            path,
            "give either damping_ratio or damping_n_s_m, not both",
        )),
        (Some(x), None) => non_negative(&format!("{path}.damping_ratio"), x, "").map(|_| ()),
        (None, Some(c)) => non_negative(&format!("{path}.damping_n_s_m"), c, "N s/m").map(|_| ()),
        (None, None) => Err(SceneError::new(
            path,
            "missing damping: give damping_ratio or damping_n_s_m",
        )),
    }
}
