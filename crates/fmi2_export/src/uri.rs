//! The resource location URI as importers pass it, turned into a native directory path.
//!
//! Forms accepted (RFC 8089 and what importers really send), percent-encoded, with or without a
//! trailing slash: `file:/a/b`, `file:///a/b`, `file://localhost/a/b`; on Windows also the drive
//! forms `file:///C:/a/b`, `file:/C:/a/b`, `file://localhost/C:/a/b`, `file://C:/a/b`, and UNC
//! shares `file://server/share/a/b` and `file:////server/share/a/b`; on POSIX `file:////a/b` is
//! the local `/a/b` (what ecos passes). Some importers pass a plain path, which is used as it is.

use std::path::PathBuf;

/// How the path of a `file:` URI maps to a path of the operating system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathStyle {
    /// `/a/b`; a URI naming another host is refused.
    Posix,
    /// `C:\a\b`, `\\server\share\a` (UNC), or `\a\b` on the current drive.
    Windows,
}

impl PathStyle {
    /// The style of the platform this library runs on.
    pub const NATIVE: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Posix
    };
}

/// The resources directory named by `location`, or an explanation of why it names none.
pub fn resource_dir(location: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(local_path(location, PathStyle::NATIVE)?);
    if path.is_dir() {
        Ok(path)
    } else {
        Err(format!(
            "resource location {location:?} is not a directory ({})",
            path.display()
        ))
    }
}

/// The path named by `location` in the given style, without looking at the file system.
pub fn local_path(location: &str, style: PathStyle) -> Result<String, String> {
    let is_file_uri = location
        .get(..5)
        .is_some_and(|s| s.eq_ignore_ascii_case("file:"));
    if !is_file_uri {
        if location.contains("://") {
            return Err(format!("resource location {location:?} is not a file: URI"));
        }
        return Ok(location.to_string());
    }
    // Four slashes: an empty authority and a path starting with "//" (RFC 3986). On Windows that
    // is the UNC form file:////server/share = file://server/share (RFC 8089 E.3.2; the URL parser
    // would otherwise drop the empty segment and lose the server). On POSIX it is a local path:
    // ecos 0.7 passes "file:///" + "/tmp/..." this way, and "//tmp" is "/tmp" there.
    let unc = location[5..].strip_prefix("////").map(|rest| match style {
        PathStyle::Windows => format!("file://{rest}"),
        PathStyle::Posix => format!("file:///{rest}"),
    });
    let parsed = url::Url::parse(unc.as_deref().unwrap_or(location))
        .map_err(|e| format!("resource location {location:?} is not a valid URI: {e}"))?;
    let host = match parsed.host_str() {
        None => "",
        Some(h) if h.eq_ignore_ascii_case("localhost") => "",
        Some(h) => h,
    };
    let path = percent_decode(parsed.path())
        .map_err(|e| format!("resource location {location:?}: {e}"))?;
    match style {
        PathStyle::Posix if host.is_empty() => Ok(without_trailing_separators(&path, '/')),
        PathStyle::Posix => Err(format!(
            "resource location {location:?} names a remote host {host:?}"
        )),
        PathStyle::Windows => Ok(windows_path(host, &path)),
    }
}

/// The Windows path of a decoded URI path (always starting with '/') on `host` ("" = this
/// machine): a drive path, a UNC path, or a path from the root of the current drive.
fn windows_path(host: &str, path: &str) -> String {
    let native = path.replace('/', "\\");
    let bytes = path.as_bytes();
    let drive = bytes.len() >= 3
        && bytes[0] == b'/'
        && bytes[1].is_ascii_alphabetic()
        && (bytes[2] == b':' || bytes[2] == b'|')
        && (bytes.len() == 3 || bytes[3] == b'/');
    let joined = if !host.is_empty() {
        format!("\\\\{host}{native}")
    } else if drive {
        // "/C:/a" or the legacy "/C|/a" -> "C:\a"
        format!("{}:\\{}", &path[1..2], native.get(4..).unwrap_or(""))
    } else {
        native
    };
    without_trailing_separators(&joined, '\\')
}

/// `p` without trailing separators, except the one of a root (`/`, `C:\`).
fn without_trailing_separators(p: &str, sep: char) -> String {
    let trimmed = p.trim_end_matches(sep);
    if trimmed.is_empty() || trimmed.ends_with(':') {
        format!("{trimmed}{sep}")
    } else {
        trimmed.to_string()
    }
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3).ok_or("truncated percent escape")?;
            out.push(
                u8::from_str_radix(hex, 16).map_err(|_| format!("bad percent escape %{hex}"))?,
            );
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "resource path is not UTF-8".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use PathStyle::{Posix, Windows};

    fn ok(location: &str, style: PathStyle) -> String {
        local_path(location, style).unwrap_or_else(|e| panic!("{location}: {e}"))
    }

    /// Every location in `forms` names `expected` in `style`.
    fn all_name(style: PathStyle, expected: &str, forms: &[&str]) {
        for loc in forms {
            assert_eq!(ok(loc, style), expected, "{loc}");
        }
    }

    #[test]
    fn ref_rfc8089_posix_forms() {
        // RFC 8089 sections 2 and E.2 (file:/a, file:///a, file://localhost/a).
        let forms = [
            "file:/tmp/hv%20res",
            "file:///tmp/hv%20res",
            "file:///tmp/hv%20res/",
            "file://localhost/tmp/hv%20res",
            "file://LOCALHOST/tmp/hv%20res/",
            "FILE:///tmp/hv%20res",
            "file:///tmp/hv res",
            "/tmp/hv res",
            // Empty authority, path "//tmp/..." (RFC 3986), which POSIX resolves as /tmp/...:
            // ecos 0.7.2 joins "file:///" and the absolute path.
            "file:////tmp/hv%20res",
        ];
        all_name(Posix, "/tmp/hv res", &forms);
        assert_eq!(ok("file:///", Posix), "/");
        assert_eq!(ok("file:///t%C3%A9st/%25", Posix), "/tést/%");
    }

    #[test]
    fn ref_rfc8089_windows_drive_forms() {
        // fmpy and Python's pathlib pass file:///C:/...; RFC 8089 appendix E.2 lists the others.
        let forms = [
            "file:///C:/Users/me/hv%20res",
            "file:///C:/Users/me/hv%20res/",
            "file:/C:/Users/me/hv%20res",
            "file://localhost/C:/Users/me/hv%20res",
            "file://C:/Users/me/hv%20res",
            "file:///C|/Users/me/hv%20res",
            "file:///C:\\Users\\me\\hv%20res",
            "C:\\Users\\me\\hv res",
        ];
        all_name(Windows, "C:\\Users\\me\\hv res", &forms);
        assert_eq!(ok("file:///D:/", Windows), "D:\\");
        assert_eq!(ok("file:///d:", Windows), "d:\\");
        // No drive: the root of the current drive (what wine maps to the Unix root on Z:).
        assert_eq!(ok("file:///tmp/res", Windows), "\\tmp\\res");
    }

    #[test]
    fn ref_rfc8089_windows_unc_forms() {
        // RFC 8089 appendix E.3: the host is the UNC server; the four-slash form is also in use.
        let forms = [
            "file://server/share/hv%20res",
            "file://server/share/hv%20res/",
            "file:////server/share/hv%20res",
        ];
        all_name(Windows, "\\\\server\\share\\hv res", &forms);
    }

    #[test]
    fn ref_refuses_what_names_no_local_directory() {
        assert!(local_path("http://example.org/x", Posix).is_err());
        assert!(local_path("http://example.org/x", Windows).is_err());
        let remote = local_path("file://remote/x", Posix).unwrap_err();
        assert!(remote.contains("remote host"), "{remote}");
        let bad = local_path("file:///tmp/%zz", Posix).unwrap_err();
        assert!(bad.contains("bad percent escape"), "{bad}");
        assert!(local_path("file:///tmp/%ff", Windows).is_err()); // not UTF-8
        assert!(resource_dir("file:///definitely/not/here").is_err());
    }

    #[test]
    fn ref_finds_a_real_directory_in_every_form_on_this_platform() {
        let dir = std::env::temp_dir().join("hv uri test");
        std::fs::create_dir_all(&dir).unwrap();
        // The platform's own form (file:///C:/... on Windows, file:///tmp/... elsewhere).
        let uri = url::Url::from_directory_path(&dir).unwrap().to_string();
        let rest = uri.strip_prefix("file:///").unwrap();
        for loc in [
            uri.clone(),
            uri.trim_end_matches('/').to_string(),
            format!("file:/{rest}"),
            format!("file://localhost/{rest}"),
            dir.to_str().unwrap().to_string(),
        ] {
            assert_eq!(resource_dir(&loc).unwrap(), dir, "{loc}");
        }
        if cfg!(not(windows)) {
            // ecos's form: "file:///" joined with the absolute path.
            let ecos = format!("file:///{}", dir.to_str().unwrap());
            assert_eq!(resource_dir(&ecos).unwrap(), dir, "{ecos}");
        }
    }
}
