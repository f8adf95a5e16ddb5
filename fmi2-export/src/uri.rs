//! Parsing of `fmuResourceLocation` (an RFC 8089 `file` URI) into a path. Importers send every form the
//! standard allows and a few it does not: `file:///p`, `file:/p`, `file://localhost/p`, `file:////p`,
//! percent-encoded characters, with or without a trailing slash. Windows paths come as a drive letter
//! (`file:///C:/p`, `file:/C:/p`, `file:C:/p`, the legacy `file:///C|/p`) or a UNC share
//! (`file://server/share/p` or `file:////server/share/p`, both `\\server\share\p`).
//!
//! The conversion is string logic for either path style ([`file_uri_to_path`]), so that both styles are
//! tested on any host; [`resource_path`] applies the style of the platform the library is built for.

use std::path::PathBuf;

/// How the file system spells a path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathStyle {
    /// Rooted at `/`, `/`-separated (Linux, macOS).
    Posix,
    /// A drive letter (`C:\p`) or a UNC share (`\\server\share\p`), `\`-separated.
    Windows,
}

impl PathStyle {
    /// The style of the platform this crate is compiled for.
    pub const NATIVE: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Posix
    };
}

/// The directory a `file` URI names on this platform, or a reason why it names none.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    native_path(file_uri_to_path(uri, PathStyle::NATIVE)?)
        .map_err(|e| format!("resource location {uri:?} {e}"))
}

#[cfg(unix)]
fn native_path(bytes: Vec<u8>) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn native_path(bytes: Vec<u8>) -> Result<PathBuf, String> {
    String::from_utf8(bytes)
        .map(PathBuf::from)
        .map_err(|_| "is not UTF-8".to_string())
}

/// The path a `file` URI names, spelt in `style`, as bytes: on Posix any bytes the percent escapes give
/// (a Unix file name need not be UTF-8), on Windows always UTF-8.
pub fn file_uri_to_path(uri: &str, style: PathStyle) -> Result<Vec<u8>, String> {
    let rest = uri
        .get(..5)
        .filter(|s| s.eq_ignore_ascii_case("file:"))
        .map(|_| &uri[5..])
        .ok_or_else(|| format!("resource location {uri:?} is not a file: URI"))?;
    // Authority form: file://host/path. Only an empty host or localhost name this machine; on Windows
    // another host is the server of a UNC share.
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) => after.split_at(after.find('/').unwrap_or(after.len())),
        None => ("", rest),
    };
    let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
    let decoded = percent_decode(path)
        .ok_or_else(|| format!("resource location {uri:?} has a bad percent escape"))?;
    match style {
        PathStyle::Posix => {
            if !local {
                return Err(format!(
                    "resource location {uri:?} names the remote host {host:?}"
                ));
            }
            if !path.starts_with('/') {
                return Err(format!("resource location {uri:?} has no absolute path"));
            }
            // Collapse leading duplicate slashes (file:////p) and drop a trailing slash.
            let mut s = decoded;
            while s.len() > 1 && s.starts_with(b"//") {
                s.remove(0);
            }
            while s.len() > 1 && s.ends_with(b"/") {
                s.pop();
            }
            Ok(s)
        }
        PathStyle::Windows => {
            let utf8 = |b: Vec<u8>| {
                String::from_utf8(b).map_err(|_| format!("resource location {uri:?} is not UTF-8"))
            };
            let path = utf8(decoded)?;
            let server = if local {
                None
            } else {
                let h = percent_decode(host)
                    .ok_or_else(|| format!("resource location {uri:?} has a bad percent escape"))?;
                Some(utf8(h)?)
            };
            windows_path(server.as_deref(), &path)
                .map(String::into_bytes)
                .map_err(|e| format!("resource location {uri:?} {e}"))
        }
    }
}

/// A Windows path from the decoded URI path (`/C:/p`, `C:/p`, `//server/share/p`) or, given `server`
/// (the URI's host), from the path of a share (`/share/p`).
fn windows_path(server: Option<&str>, path: &str) -> Result<String, String> {
    let trimmed = path.trim_start_matches('/');
    let leading = path.len() - trimmed.len();
    // `C:` or the legacy `C|`, alone or before a separator.
    let b = trimmed.as_bytes();
    let drive = server.is_none()
        && b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && (b[1] == b':' || b[1] == b'|')
        && (b.len() == 2 || b[2] == b'/' || b[2] == b'\\');
    let (prefix, tail) = if drive {
        (format!("{}:\\", &trimmed[..1]), &trimmed[2..])
    } else if let Some(server) = server {
        if leading == 0 {
            return Err("has no share after the server name".into());
        }
        if server.contains([':', '\\', '/']) {
            return Err(format!("names the server {server:?}, not a server name"));
        }
        (format!("\\\\{server}\\"), trimmed)
    } else if leading >= 2 {
        // file:////server/share/p: the server is the first segment.
        let (server, share) = trimmed.split_at(trimmed.find('/').unwrap_or(trimmed.len()));
        return windows_path(Some(server), share);
    } else if leading == 1 {
        return Err("has no drive letter or server (a Windows path needs one)".into());
    } else {
        return Err("has no absolute path".into());
    };
    let tail = tail
        .replace('/', "\\")
        .trim_start_matches('\\')
        .trim_end_matches('\\')
        .to_string();
    if server.is_some() && tail.split('\\').next().is_none_or(str::is_empty) {
        return Err("has no share after the server name".into());
    }
    Ok(prefix + &tail)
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

    fn posix(uri: &str) -> Result<String, String> {
        file_uri_to_path(uri, PathStyle::Posix).map(|b| String::from_utf8(b).unwrap())
    }

    fn windows(uri: &str) -> Result<String, String> {
        file_uri_to_path(uri, PathStyle::Windows).map(|b| String::from_utf8(b).unwrap())
    }

    #[test]
    fn posix_style_keeps_bytes_and_reads_drive_letters_as_names() {
        assert_eq!(posix("FILE:///tmp/x").unwrap(), "/tmp/x");
        assert_eq!(posix("file:///").unwrap(), "/");
        assert_eq!(posix("file:///C:/x").unwrap(), "/C:/x");
        assert_eq!(
            file_uri_to_path("file:///tmp/%FF", PathStyle::Posix).unwrap(),
            b"/tmp/\xff"
        );
        assert!(posix("file://server/share/x").is_err());
        assert!(posix("file:C:/x").is_err());
    }

    #[test]
    fn windows_style_reads_drive_letters() {
        for uri in [
            "file:///C:/my%20fmu/resources",
            "file:///C:/my%20fmu/resources/",
            "file:/C:/my%20fmu/resources",
            "file:C:/my%20fmu/resources",
            "file://localhost/C:/my%20fmu/resources",
            "file:////C:/my%20fmu/resources",
            "file:///C|/my%20fmu/resources",
            "file:///C%3A/my%20fmu/resources",
            "file:///C:/my fmu/resources",
            "file:///C:\\my fmu\\resources",
        ] {
            assert_eq!(windows(uri).unwrap(), r"C:\my fmu\resources", "{uri}");
        }
        assert_eq!(windows("file:///d:/x").unwrap(), r"d:\x");
        assert_eq!(windows("file:///C:/").unwrap(), r"C:\");
        assert_eq!(windows("file:///C:").unwrap(), r"C:\");
        assert_eq!(windows("file:///C:/caf%C3%A9").unwrap(), "C:\\caf\u{e9}");
    }

    #[test]
    fn windows_style_reads_unc_shares() {
        for uri in [
            "file://server/share/x/y",
            "file://server/share/x/y/",
            "file:////server/share/x/y",
            "file://///server/share/x/y",
            "file://server/share/x%2Fy",
        ] {
            assert_eq!(windows(uri).unwrap(), r"\\server\share\x\y", "{uri}");
        }
        assert_eq!(windows("file://server/share").unwrap(), r"\\server\share");
        assert_eq!(windows("file://server/share/").unwrap(), r"\\server\share");
        assert_eq!(
            windows("file://my%20server/my%20share").unwrap(),
            r"\\my server\my share"
        );
    }

    #[test]
    fn windows_style_refuses_what_names_no_windows_path() {
        for uri in [
            "http://server/share",
            "file://server",
            "file://server/",
            "file:////server",
            "file:///tmp/x",
            "file:relative/x",
            "file:///C:/a%zzb",
            "file://ser%zzver/share",
            "file:///C:/%FF",
            "file://C:/x",
            "file:///CD:/x",
        ] {
            assert!(windows(uri).is_err(), "{uri} gave {:?}", windows(uri));
        }
    }
}
