//! FMU state: the adapter's bookkeeping (mode, times) around the model's
//! own state. Serialized, little-endian:
//! `magic (8 bytes, the model's) | version u32 | guid (u32 length + UTF-8) |
//!  mode u32 | t_host f64 | t_start f64 | t_stop f64 (NaN: none) |
//!  payload length u64 | the model's payload | FNV-1a 64 of every byte before it`.

use crate::hash::fnv1a64;
use crate::model::Info;
use crate::modes::Mode;

/// What `fmi2GetFMUstate` captures.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuState<S> {
    /// Mode of the instance when captured.
    pub mode: Mode,
    /// Host communication time \[s\].
    pub t_host_s: f64,
    /// `fmi2SetupExperiment` start time \[s\].
    pub t_start_s: f64,
    /// Declared stop time \[s\].
    pub t_stop_s: Option<f64>,
    /// The model's part.
    pub model: S,
}

impl<S> FmuState<S> {
    /// The blob of `fmi2SerializeFMUstate`, the model's part already bytes.
    pub fn serialize<T>(&self, info: &Info<T>, guid: &str, payload: &[u8]) -> Vec<u8> {
        let mut w = Vec::with_capacity(64 + guid.len() + payload.len());
        w.extend_from_slice(info.state_magic);
        w.extend_from_slice(&info.state_version.to_le_bytes());
        w.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        w.extend_from_slice(guid.as_bytes());
        w.extend_from_slice(&self.mode.as_u32().to_le_bytes());
        for t in [
            self.t_host_s,
            self.t_start_s,
            self.t_stop_s.unwrap_or(f64::NAN),
        ] {
            w.extend_from_slice(&t.to_le_bytes());
        }
        w.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        w.extend_from_slice(payload);
        let sum = fnv1a64(&w);
        w.extend_from_slice(&sum.to_le_bytes());
        w
    }
}

/// Reads the framing front to back, naming what is missing.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| {
                format!(
                    "FMU state truncated: {n} bytes announced at byte {}, {} left",
                    self.pos,
                    self.bytes.len() - self.pos
                )
            })?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
}

/// Inverse of [`FmuState::serialize`]: the adapter's part and the model's
/// payload; refuses a foreign, truncated or corrupted blob.
pub fn deserialize<'a, T>(
    bytes: &'a [u8],
    info: &Info<T>,
    guid: &str,
) -> Result<(FmuState<()>, &'a [u8]), String> {
    let magic = info.state_magic;
    if bytes.len() < magic.len() + 4 + 8 || &bytes[..8] != magic {
        return Err(format!(
            "{} bytes are not a {} FMU state (magic bytes missing)",
            bytes.len(),
            info.model_name
        ));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a64(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err(format!(
            "checksum mismatch: the {}-byte FMU state is corrupted or truncated",
            bytes.len()
        ));
    }
    let mut r = Reader {
        bytes: body,
        pos: magic.len(),
    };
    let version = r.u32()?;
    if version != info.state_version {
        return Err(format!(
            "FMU state format version {version}, expected {}",
            info.state_version
        ));
    }
    let n = r.u32()? as usize;
    let g = r.take(n)?;
    if g != guid.as_bytes() {
        return Err(format!(
            "FMU state is from the FMU {}, expected {guid}",
            String::from_utf8_lossy(g)
        ));
    }
    let m = r.u32()?;
    let mode = Mode::from_u32(m).ok_or_else(|| format!("FMU state mode {m} is not a mode"))?;
    let (t_host_s, t_start_s, t_stop) = (r.f64()?, r.f64()?, r.f64()?);
    let len = usize::try_from(r.u64()?).unwrap_or(usize::MAX);
    let payload = r.take(len)?;
    if r.pos != body.len() {
        return Err(format!(
            "FMU state has {} bytes after its payload, expected none",
            body.len() - r.pos
        ));
    }
    check_mode_and_times(mode, t_host_s, t_start_s, t_stop)?;
    let st = FmuState {
        mode,
        t_host_s,
        t_start_s,
        t_stop_s: (!t_stop.is_nan()).then_some(t_stop),
        model: (),
    };
    Ok((st, payload))
}

/// A state the instance may take: not Fatal (nothing continues from it),
/// finite host and start times with the host's time at or after the start,
/// and a stop time (NaN: none) not before the start.
fn check_mode_and_times(
    mode: Mode,
    t_host_s: f64,
    t_start_s: f64,
    t_stop_s: f64,
) -> Result<(), String> {
    if mode == Mode::Fatal {
        return Err(
            "FMU state is in mode Fatal: expected a state an instance can continue from".into(),
        );
    }
    if !(t_host_s.is_finite() && t_start_s.is_finite()) {
        return Err(format!(
            "FMU state times: time {t_host_s} s, start {t_start_s} s: expected finite values"
        ));
    }
    if t_host_s < t_start_s {
        return Err(format!(
            "FMU state time {t_host_s} s is before its start time {t_start_s} s"
        ));
    }
    let stop_ok = t_stop_s.is_nan() || (t_stop_s.is_finite() && t_stop_s >= t_start_s);
    if !stop_ok {
        return Err(format!(
            "FMU state stop time {t_stop_s} s: expected none or a finite time at or after the start {t_start_s} s"
        ));
    }
    Ok(())
}

/// The model's time `t_model_s` (after the start) agrees with the frame's
/// host time, to the rounding of the host's sum of steps.
pub fn check_time(frame: &FmuState<()>, t_model_s: f64) -> Result<(), String> {
    let expected = frame.t_host_s - frame.t_start_s;
    let tol = 1e-9 * frame.t_host_s.abs().max(frame.t_start_s.abs()).max(1.0);
    if !t_model_s.is_finite() || (t_model_s - expected).abs() > tol {
        return Err(format!(
            "FMU state model time {t_model_s} s after the start does not match its time {} s (start {} s): expected {expected} s",
            frame.t_host_s, frame.t_start_s
        ));
    }
    Ok(())
}
