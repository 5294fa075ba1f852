//! VTK XML unstructured grids (`.vtu`) as blk, meshio, ParaView and VTK
//! write them: every `<Piece>`, arrays `ascii`, inline `binary` (base64)
//! or `appended` raw data, little- or big-endian, `UInt32`/`UInt64`
//! headers, uncompressed or zlib-compressed (`vtkZLibDataCompressor`).

use super::{bad, vtk::add_vtk_cell, Bytes, FileMesh, ReadError};
use glam::DVec3;
use std::collections::BTreeMap;

/// A tag's attributes.
type Attrs = BTreeMap<String, String>;

/// One `<DataArray>`: its attributes and inline text (empty when appended).
struct DataArray {
    attrs: Attrs,
    text: String,
}

/// The file's settings that every binary array needs.
struct Encoding {
    big_endian: bool,
    header_bytes: usize,
    compressed: bool,
}

pub fn read(data: &[u8]) -> Result<FileMesh, ReadError> {
    // the XML part: everything before raw appended data
    let xml_end = find(data, b"<AppendedData").unwrap_or(data.len());
    let xml = std::str::from_utf8(&data[..xml_end])
        .map_err(|_| ReadError("the XML part of the file is not UTF-8".into()))?;
    let file = tag(xml, "VTKFile").ok_or_else(|| ReadError("not a VTK XML file".into()))?;
    if file.get("type").map(String::as_str) != Some("UnstructuredGrid") {
        return bad(format!(
            "a VTK XML file of type {}: blk view reads UnstructuredGrid (.vtu)",
            file.get("type").map_or("?", String::as_str)
        ));
    }
    let enc = Encoding {
        big_endian: file.get("byte_order").map(String::as_str) == Some("BigEndian"),
        header_bytes: match file.get("header_type").map(String::as_str) {
            None | Some("UInt32") => 4,
            Some("UInt64") => 8,
            Some(other) => return bad(format!("header_type {other}")),
        },
        compressed: match file.get("compressor").map(String::as_str) {
            None | Some("") => false,
            Some("vtkZLibDataCompressor") => true,
            Some(other) => {
                return bad(format!(
                    "arrays compressed by {other} are not read (zlib is)"
                ))
            }
        },
    };
    let appended = appended_data(data, xml_end)?;
    let mut mesh = FileMesh::default();
    let mut rest = xml;
    while let Some(at) = rest.find("<Piece") {
        rest = &rest[at + 6..];
        let end = rest.find("</Piece>").unwrap_or(rest.len());
        let piece = &rest[..end];
        rest = &rest[end..];
        let first = mesh.points.len() as i64;
        let points_part =
            section(piece, "Points").ok_or_else(|| ReadError("a piece has no <Points>".into()))?;
        let cells_part =
            section(piece, "Cells").ok_or_else(|| ReadError("a piece has no <Cells>".into()))?;
        let points = arrays(points_part)
            .into_iter()
            .next()
            .ok_or_else(|| ReadError("<Points> has no DataArray".into()))?;
        let xs = values(&points, &enc, appended)?;
        let comps: usize = points
            .attrs
            .get("NumberOfComponents")
            .and_then(|c| c.parse().ok())
            .unwrap_or(3);
        if comps != 3 {
            return bad(format!("points with {comps} components"));
        }
        mesh.points.extend(
            xs.chunks_exact(3)
                .map(|p| DVec3::new(p[0].as_f64(), p[1].as_f64(), p[2].as_f64())),
        );
        let cells = arrays(cells_part);
        let named = |name: &str| -> Result<Vec<i64>, ReadError> {
            let a = cells
                .iter()
                .find(|a| a.attrs.get("Name").map(String::as_str) == Some(name))
                .ok_or_else(|| ReadError(format!("<Cells> has no `{name}` array")))?;
            values(a, &enc, appended)?
                .iter()
                .map(|v| v.as_i64())
                .collect()
        };
        let conn = named("connectivity")?;
        let offsets = named("offsets")?;
        let types = named("types")?;
        if offsets.len() != types.len() {
            return bad("the numbers of cell offsets and cell types differ");
        }
        let mut start = 0i64;
        for (&end, &ty) in offsets.iter().zip(&types) {
            if end < start || end as usize > conn.len() {
                return bad("the cell offsets do not fit the connectivity");
            }
            let ids: Vec<i64> = conn[start as usize..end as usize]
                .iter()
                .map(|&i| i + first)
                .collect();
            add_vtk_cell(&mut mesh, ty, &ids)?;
            start = end;
        }
    }
    if mesh.points.is_empty() {
        return bad("the file has no <Piece> with points");
    }
    Ok(mesh)
}

/// The raw bytes after `<AppendedData …>`'s `_`, if the file has them.
fn appended_data(data: &[u8], at: usize) -> Result<Option<&[u8]>, ReadError> {
    if at >= data.len() {
        return Ok(None);
    }
    let close =
        find(&data[at..], b">").ok_or_else(|| ReadError("<AppendedData> is not closed".into()))?;
    let head = String::from_utf8_lossy(&data[at..at + close]);
    if head.contains("base64") {
        return bad("appended base64 data is not read (raw appended or inline arrays are)");
    }
    let after = &data[at + close + 1..];
    let underscore =
        find(after, b"_").ok_or_else(|| ReadError("<AppendedData> has no `_` mark".into()))?;
    Ok(Some(&after[underscore + 1..]))
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

/// The attributes of the first `<name …>` tag.
fn tag(xml: &str, name: &str) -> Option<Attrs> {
    let at = xml.find(&format!("<{name}"))?;
    let rest = &xml[at + 1 + name.len()..];
    let end = rest.find('>')?;
    Some(attributes(&rest[..end]))
}

fn attributes(s: &str) -> Attrs {
    let mut out = Attrs::new();
    let mut rest = s;
    while let Some(eq) = rest.find('=') {
        let key = rest[..eq].trim().trim_start_matches('/').to_string();
        let after = rest[eq + 1..].trim_start();
        let Some(q) = after.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            break;
        };
        let Some(close) = after[1..].find(q) else {
            break;
        };
        out.insert(
            key.split_whitespace().last().unwrap_or("").to_string(),
            after[1..1 + close].to_string(),
        );
        rest = &after[close + 2..];
    }
    out
}

/// The text between `<name…>` and `</name>`.
fn section<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let open = xml.find(&format!("<{name}"))?;
    let start = open + xml[open..].find('>')? + 1;
    let end = xml[start..].find(&format!("</{name}>"))? + start;
    Some(&xml[start..end])
}

fn arrays(xml: &str) -> Vec<DataArray> {
    let mut out = vec![];
    let mut rest = xml;
    while let Some(at) = rest.find("<DataArray") {
        rest = &rest[at + 10..];
        let Some(end) = rest.find('>') else { break };
        let head = &rest[..end];
        let attrs = attributes(head);
        rest = &rest[end + 1..];
        let mut text = String::new();
        if !head.trim_end().ends_with('/') {
            let close = rest.find("</DataArray>").unwrap_or(rest.len());
            text = rest[..close].to_string();
            rest = &rest[close..];
        }
        out.push(DataArray { attrs, text });
    }
    out
}

/// A number of an array, kept as read.
#[derive(Clone, Copy)]
enum Num {
    F(f64),
    I(i64),
}

impl Num {
    fn as_f64(self) -> f64 {
        match self {
            Num::F(x) => x,
            Num::I(i) => i as f64,
        }
    }
    fn as_i64(self) -> Result<i64, ReadError> {
        match self {
            Num::I(i) => Ok(i),
            Num::F(x) if x.fract() == 0.0 && x.abs() < 9e15 => Ok(x as i64),
            Num::F(x) => bad(format!("{x} where an integer belongs")),
        }
    }
}

fn values(a: &DataArray, enc: &Encoding, appended: Option<&[u8]>) -> Result<Vec<Num>, ReadError> {
    let ty = a.attrs.get("type").map_or("Float32", String::as_str);
    let (size, float, signed) = match ty {
        "Float32" => (4, true, true),
        "Float64" => (8, true, true),
        "Int8" => (1, false, true),
        "UInt8" => (1, false, false),
        "Int16" => (2, false, true),
        "UInt16" => (2, false, false),
        "Int32" => (4, false, true),
        "UInt32" => (4, false, false),
        "Int64" => (8, false, true),
        "UInt64" => (8, false, false),
        other => return bad(format!("DataArray type {other}")),
    };
    let format = a.attrs.get("format").map_or("ascii", String::as_str);
    let bytes: Vec<u8> = match format {
        "ascii" => {
            return a
                .text
                .split_ascii_whitespace()
                .map(|w| {
                    if float {
                        w.parse().map(Num::F).ok()
                    } else {
                        w.parse().map(Num::I).ok()
                    }
                })
                .collect::<Option<Vec<_>>>()
                .ok_or_else(|| {
                    ReadError("an ASCII array holds a word that is not a number".into())
                });
        }
        "binary" => unpack(&base64(&a.text)?, enc)?,
        "appended" => {
            let all = appended
                .ok_or_else(|| ReadError("an appended array but no <AppendedData>".into()))?;
            let offset: usize = a
                .attrs
                .get("offset")
                .and_then(|o| o.parse().ok())
                .ok_or_else(|| ReadError("an appended array without an offset".into()))?;
            if offset > all.len() {
                return bad("an appended array's offset is past the end of the file");
            }
            unpack(&all[offset..], enc)?
        }
        other => return bad(format!("DataArray format {other}")),
    };
    let mut b = Bytes::new(&bytes, enc.big_endian);
    let n = bytes.len() / size;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        out.push(match (float, size) {
            (true, 4) => Num::F(b.f32()? as f64),
            (true, _) => Num::F(b.f64()?),
            _ => Num::I(b.int(size, signed)?),
        });
    }
    Ok(out)
}

/// An array's bytes from its header and (compressed) data.
fn unpack(data: &[u8], enc: &Encoding) -> Result<Vec<u8>, ReadError> {
    let mut b = Bytes::new(data, enc.big_endian);
    let header = |b: &mut Bytes| -> Result<usize, ReadError> {
        let v = if enc.header_bytes == 8 {
            b.u64()?
        } else {
            b.u32()? as u64
        };
        usize::try_from(v).map_err(|_| ReadError("an array header too large".into()))
    };
    if !enc.compressed {
        let n = header(&mut b)?;
        return Ok(b.take(n)?.to_vec());
    }
    let blocks = header(&mut b)?;
    let _block_size = header(&mut b)?;
    let _last_size = header(&mut b)?;
    let sizes: Vec<usize> = (0..blocks.min(data.len()))
        .map(|_| header(&mut b))
        .collect::<Result<_, _>>()?;
    let mut out = vec![];
    for s in sizes {
        let chunk = b.take(s)?;
        use std::io::Read;
        flate2::read::ZlibDecoder::new(chunk)
            .read_to_end(&mut out)
            .map_err(|e| ReadError(format!("a compressed array does not decompress: {e}")))?;
    }
    Ok(out)
}

/// Base64 text decoded, padding allowed between parts (VTK encodes an
/// array's header and its data one after the other).
pub fn base64(text: &str) -> Result<Vec<u8>, ReadError> {
    fn value(c: u8) -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => return None,
        } as u32)
    }
    let chars: Vec<u8> = text.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
    if !chars.len().is_multiple_of(4) {
        return bad("a base64 array's length is not a multiple of 4");
    }
    let mut out = Vec::with_capacity(chars.len() / 4 * 3);
    for g in chars.chunks_exact(4) {
        let pad = g.iter().rev().take_while(|&&c| c == b'=').count();
        if pad > 2 {
            return bad("bad base64 padding");
        }
        let mut v = 0u32;
        for &c in &g[..4 - pad] {
            v = (v << 6)
                | value(c).ok_or_else(|| ReadError("a binary array is not base64".into()))?;
        }
        v <<= 6 * pad as u32;
        let bytes = [(v >> 16) as u8, (v >> 8) as u8, v as u8];
        out.extend_from_slice(&bytes[..3 - pad]);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn base64_in_parts() {
        // "ab" and "cde" encoded separately, each padded
        assert_eq!(super::base64("YWI=Y2Rl").unwrap(), b"abcde");
        assert_eq!(super::base64("YQ==").unwrap(), b"a");
        assert!(super::base64("YQ=").is_err());
    }
}
