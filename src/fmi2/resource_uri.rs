//! fmuResourceLocation (an RFC 3986 `file` URI) to a local path: `file:///abs`, `file:/abs` and
//! `file://localhost/abs`, percent-decoded (spaces, non-ASCII as UTF-8 bytes).

use std::path::PathBuf;

pub fn to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
        .ok_or_else(|| format!("resource location '{uri}' is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // With an authority: empty or localhost, then the absolute path.
        let slash = after.find('/').ok_or_else(|| format!("resource location '{uri}' has no path"))?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!("resource location '{uri}' names a remote host '{host}'"));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location '{uri}' is not an absolute path"));
    }
    // Drop a query or fragment; they have no meaning for a folder.
    let path = path.split(['?', '#']).next().unwrap_or(path);
    let decoded = percent_decode(path).ok_or_else(|| format!("resource location '{uri}' has a bad %-escape"))?;
    let text = String::from_utf8(decoded).map_err(|_| format!("resource location '{uri}' is not UTF-8"))?;
    Ok(PathBuf::from(text))
}

fn percent_decode(s: &str) -> Option<Vec<u8>> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_three_forms_and_decodes() {
        for uri in ["file:///tmp/a%20b/res", "file:/tmp/a%20b/res", "file://localhost/tmp/a%20b/res"] {
            assert_eq!(to_path(uri).unwrap(), PathBuf::from("/tmp/a b/res"), "{uri}");
        }
        assert_eq!(to_path("file:///tmp/M%C3%BCller/r/").unwrap(), PathBuf::from("/tmp/Müller/r/"));
        // Unescaped non-ASCII, as some importers send it.
        assert_eq!(to_path("file:///tmp/Müller").unwrap(), PathBuf::from("/tmp/Müller"));
    }

    #[test]
    fn rejects_what_is_not_a_local_absolute_file_uri() {
        for uri in ["http://x/y", "file://server/share", "file:relative", "file:///a%2", "file:///a%zz", "file:///%ff"] {
            assert!(to_path(uri).is_err(), "{uri}");
        }
    }
}
