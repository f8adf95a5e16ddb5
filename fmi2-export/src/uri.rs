//! Parsing of `fmuResourceLocation` (an RFC 3986 `file` URI) into a path. Importers send every form the
//! standard allows and a few it does not: `file:///p`, `file:/p`, `file://localhost/p`, `file:////p`,
//! percent-encoded characters, with or without a trailing slash.

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::path::PathBuf;

/// The directory a `file` URI names, or a reason why it names none.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
        .ok_or_else(|| format!("resource location {uri:?} is not a file: URI"))?;
    // Authority form: file://host/path. Only an empty host or localhost name this machine.
    let path = if let Some(after) = rest.strip_prefix("//") {
        if after.starts_with('/') {
            after
        } else {
            let (host, p) = after.split_at(after.find('/').unwrap_or(after.len()));
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!(
                    "resource location {uri:?} names the remote host {host:?}"
                ));
            }
            p
        }
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location {uri:?} has no absolute path"));
    }
    let decoded = percent_decode(path)
        .ok_or_else(|| format!("resource location {uri:?} has a bad percent escape"))?;
    // Collapse leading duplicate slashes (file:////p) and drop a trailing slash.
    let mut s = decoded;
    while s.len() > 1 && s.starts_with(b"//") {
        s.remove(0);
    }
    while s.len() > 1 && s.ends_with(b"/") {
        s.pop();
    }
    Ok(PathBuf::from(OsString::from_vec(s)))
}

fn percent_decode(s: &str) -> Option<Vec<u8>> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_every_form_importers_send() {
        let want = PathBuf::from("/tmp/my fmu/resources");
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:///tmp/my%20fmu/resources/",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
            "file:////tmp/my%20fmu/resources",
            "file:///tmp/my fmu/resources",
        ] {
            assert_eq!(resource_path(uri).unwrap(), want, "{uri}");
        }
    }

    #[test]
    fn refuses_what_is_not_a_local_file_uri() {
        assert!(resource_path("http://x/y").is_err());
        assert!(resource_path("file://remote/x").is_err());
        assert!(resource_path("file:relative/x").is_err());
        assert!(resource_path("file:///a%zzb").is_err());
        assert!(resource_path("/tmp/plain/path").is_err());
    }
}
