//! Where the FMU's resources are: `fmuResourceLocation` parsed as a file URI
//! (RFC 8089: `file:/p`, `file:///p`, `file://localhost/p`, percent-escapes),
//! or, when the host gives none, `../../resources` from the directory of this
//! shared library (`binaries/linux64/tethernet.so` inside the unpacked FMU).

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::path::PathBuf;

/// The local path of a `file:` URI. Also accepts a plain absolute path,
/// which some hosts pass.
pub fn path_from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = match uri.get(..5) {
        Some(s) if s.eq_ignore_ascii_case("file:") => &uri[5..],
        _ if uri.starts_with('/') => return Ok(PathBuf::from(uri)),
        _ => return Err(format!("`{uri}` is not a file: URI")),
    };
    let path = if let Some(p) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let slash = p
            .find('/')
            .ok_or_else(|| format!("`{uri}` has no path after the host"))?;
        let host = &p[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "`{uri}` names the remote host `{host}`; only local files are supported"
            ));
        }
        &p[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return Err(format!(
            "`{uri}` has a relative path; expected file:///absolute/path"
        ));
    };
    Ok(PathBuf::from(OsString::from_vec(percent_decode(path)?)))
}

fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok());
            let v = hex
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent-escape at byte {i} of `{s}`"))?;
            out.push(v);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// `<dir of this library>/../../resources`, found with `dladdr`.
pub fn default_resource_dir() -> Option<PathBuf> {
    let mut info = libc::Dl_info {
        dli_fname: std::ptr::null(),
        dli_fbase: std::ptr::null_mut(),
        dli_sname: std::ptr::null(),
        dli_saddr: std::ptr::null_mut(),
    };
    let addr = default_resource_dir as *const libc::c_void;
    // SAFETY: dladdr only reads the loader's tables; `info` is a valid out-pointer.
    if unsafe { libc::dladdr(addr, &mut info) } == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: dli_fname is a NUL-terminated string owned by the loader.
    let lib = unsafe { std::ffi::CStr::from_ptr(info.dli_fname) };
    let lib = PathBuf::from(OsString::from_vec(lib.to_bytes().to_vec()));
    let lib = std::fs::canonicalize(&lib).unwrap_or(lib);
    Some(lib.parent()?.join("../../resources"))
}
