//! Reading a glTF file's bytes defensively: files are read with a size cap and charged to the file's budget, GLB
//! chunks are split here with every length checked (never by the gltf crate's importers, which allocate what a
//! header claims), and buffer URIs are resolved here: data URIs, or relative paths inside the asset's folder.

use std::io::Read;
use std::path::{Component, Path, PathBuf};

use base64::Engine;

use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};

/// The largest .gltf/.glb file, or external buffer, that is read at all.
pub const MAX_FILE_BYTES: u64 = 512 * 1024 * 1024;

/// A file's JSON text and, for a GLB, its BIN chunk.
pub(crate) struct Container {
    /// The JSON chunk (or the whole file, for .gltf).
    pub json: Vec<u8>,
    /// The GLB BIN chunk, if any.
    pub bin: Option<Vec<u8>>,
}

/// Reads `path` whole if it is at most [`MAX_FILE_BYTES`] and fits the budget; never trusts the size the
/// metadata reports (a file that grows while read is still cut at the cap).
pub(crate) fn read_capped(path: &Path, budget: &mut MemoryBudget) -> Result<Vec<u8>, Problem> {
    let io = |e: std::io::Error| Problem::Io {
        what: path.display().to_string(),
        reason: e.to_string(),
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let len = file.metadata().map_err(io)?.len();
    if len > MAX_FILE_BYTES {
        return Err(Problem::Budget(format!(
            "{} is {len} bytes, over the {MAX_FILE_BYTES}-byte limit",
            path.display()
        )));
    }
    budget.charge(len, &path.display().to_string())?;
    let mut bytes = Vec::with_capacity(len as usize);
    file.take(len).read_to_end(&mut bytes).map_err(io)?;
    Ok(bytes)
}

/// Checks bytes already in memory against the same cap and budget as [`read_capped`].
pub(crate) fn charge_bytes(bytes: &[u8], budget: &mut MemoryBudget) -> Result<(), Problem> {
    let len = bytes.len() as u64;
    if len > MAX_FILE_BYTES {
        return Err(Problem::Budget(format!(
            "{len} bytes, over the {MAX_FILE_BYTES}-byte limit"
        )));
    }
    budget.charge(len, "the file's bytes")
}

fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    bytes
        .get(at..at.checked_add(4)?)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// Splits a file into JSON and BIN: a GLB container (starting with `glTF`) is checked chunk by chunk; anything
/// else is taken as JSON text.
pub(crate) fn split_container(bytes: Vec<u8>, warnings: &mut Warnings) -> Result<Container, Problem> {
    if !bytes.starts_with(b"glTF") {
        return Ok(Container { json: bytes, bin: None });
    }
    let glb = |m: &str| Problem::Glb(m.to_string());
    let version = u32_at(&bytes, 4).ok_or_else(|| glb("the 12-byte header is truncated"))?;
    if version != 2 {
        return Err(glb(&format!("version {version} is not 2")));
    }
    let length = u32_at(&bytes, 8).ok_or_else(|| glb("the 12-byte header is truncated"))? as usize;
    if length > bytes.len() {
        return Err(glb(&format!(
            "the header claims {length} bytes but the file has {}",
            bytes.len()
        )));
    }
    if length < 12 {
        return Err(glb(&format!(
            "the header claims {length} bytes, less than the header itself"
        )));
    }
    if length < bytes.len() {
        warnings.push(
            WarningKind::Data,
            "GLB",
            format!(
                "{} bytes after the {length} the header claims are ignored",
                bytes.len() - length
            ),
        );
    }
    let (mut json, mut bin) = (None, None);
    let mut at = 12usize;
    let mut first = true;
    while at < length {
        let header = |what| glb(&format!("chunk header at byte {at} is truncated ({what})"));
        let len = u32_at(&bytes[..length], at).ok_or_else(|| header("length"))? as usize;
        let kind = u32_at(&bytes[..length], at + 4).ok_or_else(|| header("type"))?;
        let start = at + 8;
        let end = start
            .checked_add(len)
            .filter(|&e| e <= length)
            .ok_or_else(|| glb(&format!("the chunk at byte {at} claims {len} bytes, past the end")))?;
        if !len.is_multiple_of(4) {
            warnings.push(
                WarningKind::Data,
                "GLB",
                format!("chunk at byte {at}: length {len} is not a multiple of 4"),
            );
        }
        match kind {
            CHUNK_JSON if first => json = Some(&bytes[start..end]),
            _ if first => return Err(glb("the first chunk is not JSON")),
            CHUNK_JSON => return Err(glb(&format!("a second JSON chunk at byte {at}"))),
            CHUNK_BIN if bin.is_some() => {
                warnings.push(
                    WarningKind::Data,
                    "GLB",
                    format!("a second BIN chunk at byte {at} is ignored"),
                );
            }
            CHUNK_BIN => bin = Some(&bytes[start..end]),
            other => warnings.push(
                WarningKind::Unsupported,
                "GLB",
                format!("chunk type {other:#010x} at byte {at} is not JSON or BIN: ignored"),
            ),
        }
        first = false;
        at = end;
    }
    let json = json.ok_or_else(|| glb("there is no JSON chunk"))?;
    if json.is_empty() {
        return Err(glb("the JSON chunk is empty"));
    }
    Ok(Container {
        json: json.to_vec(),
        bin: bin.map(<[u8]>::to_vec),
    })
}

/// Where a buffer's bytes come from, resolved.
pub(crate) enum BufferSource<'a> {
    /// The GLB BIN chunk.
    Bin,
    /// Data in a `data:` URI.
    Data {
        /// The media type.
        mime: &'a str,
        /// The text after the comma.
        payload: &'a str,
        /// The payload is base64 (else %-encoded bytes).
        base64: bool,
    },
    /// A file inside the asset's folder.
    File(PathBuf),
}

/// Resolves a buffer's URI (`None`: the GLB BIN chunk) against the asset's folder `base`.
pub(crate) fn resolve_uri<'a>(uri: Option<&'a str>, base: &Path) -> Result<BufferSource<'a>, String> {
    let Some(uri) = uri else {
        return Ok(BufferSource::Bin);
    };
    if let Some(rest) = uri.strip_prefix("data:") {
        let (header, payload) = rest.split_once(',').ok_or("the data URI has no comma")?;
        let (mime, base64) = match header.strip_suffix(";base64") {
            Some(mime) => (mime, true),
            None => (header, false),
        };
        return Ok(BufferSource::Data { mime, payload, base64 });
    }
    let decoded = percent_decode(uri)?;
    if decoded.contains(':') || decoded.starts_with('/') || decoded.starts_with('\\') {
        return Err(format!(
            "URI {uri:?} is absolute or has a scheme; only relative paths and data URIs are read"
        ));
    }
    let relative = Path::new(&decoded);
    if relative
        .components()
        .any(|c| !matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return Err(format!("URI {uri:?} leaves the asset's folder"));
    }
    if decoded.is_empty() {
        return Err("the URI is empty".into());
    }
    Ok(BufferSource::File(base.join(relative)))
}

/// Decodes `%XX` escapes (RFC 3986); a malformed escape or one that is not UTF-8 is an error.
fn percent_decode(uri: &str) -> Result<String, String> {
    String::from_utf8(percent_decode_bytes(uri)?).map_err(|_| format!("URI {uri:?} does not decode to UTF-8"))
}

/// Decodes `%XX` escapes into bytes; a malformed escape is an error.
fn percent_decode_bytes(uri: &str) -> Result<Vec<u8>, String> {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = uri
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("URI {uri:?} has a malformed %-escape"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// Decodes a data URI's payload (base64, or %-encoded bytes) after charging its decoded size to the budget.
pub(crate) fn decode_data(
    payload: &str,
    base64: bool,
    budget: &mut MemoryBudget,
    what: &str,
) -> Result<Vec<u8>, Problem> {
    budget.charge(payload.len() as u64 / 4 * 3 + 3, what)?;
    if !base64 {
        return percent_decode_bytes(payload).map_err(|e| Problem::data(what, e));
    }
    base64::engine::general_purpose::STANDARD
        .decode(payload)
        .map_err(|e| Problem::data(what, format!("bad base64: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_uris_resolve_inside_the_folder_and_escapes_are_refused() {
        let base = Path::new("/models/box");
        match resolve_uri(Some("data/my%20box.bin"), base) {
            Ok(BufferSource::File(p)) => assert_eq!(p, Path::new("/models/box/data/my box.bin")),
            _ => panic!("a relative path resolves"),
        }
        for bad in [
            "../secret.bin",
            "/etc/passwd",
            "file:///etc/passwd",
            "%2e%2e/x.bin",
            "a/../../b",
            "%zz",
            "",
        ] {
            assert!(resolve_uri(Some(bad), base).is_err(), "{bad}");
        }
        assert!(matches!(resolve_uri(None, base), Ok(BufferSource::Bin)));
    }

    fn glb(chunks: &[(u32, &[u8])]) -> Vec<u8> {
        let mut body = Vec::new();
        for (kind, data) in chunks {
            body.extend((data.len() as u32).to_le_bytes());
            body.extend(kind.to_le_bytes());
            body.extend(*data);
        }
        let mut out = b"glTF".to_vec();
        out.extend(2u32.to_le_bytes());
        out.extend((12 + body.len() as u32).to_le_bytes());
        out.extend(body);
        out
    }

    #[test]
    fn glb_chunks_are_split_and_their_lengths_checked() {
        let mut w = Warnings::default();
        let c = split_container(glb(&[(CHUNK_JSON, b"{}  "), (CHUNK_BIN, b"abcd")]), &mut w).unwrap();
        assert_eq!(
            (c.json.as_slice(), c.bin.as_deref()),
            (&b"{}  "[..], Some(&b"abcd"[..]))
        );
        assert!(w.0.is_empty());
        let mut lying = glb(&[(CHUNK_JSON, b"{}  ")]);
        lying[12..16].copy_from_slice(&1000u32.to_le_bytes());
        assert!(split_container(lying, &mut w).is_err());
        assert!(split_container(glb(&[(CHUNK_BIN, b"abcd")]), &mut w).is_err());
        assert!(split_container(b"glTF\x02\0\0".to_vec(), &mut w).is_err());
    }
}
