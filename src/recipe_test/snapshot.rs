//! The snapshot of one recipe: its text format (v1), and comparing two.

use super::*;

// ---------------------------------------------------------------- hashing

/// FNV-1a, 64 bit: a small, stable content hash (not cryptographic; it
/// only has to notice that output changed).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

// ---------------------------------------------------------------- model

/// What a recipe produced: its diagnostics, blocks and written files.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub tolerance: f64,
    /// The recipe is expected to fail (with the errors in `diagnostics`).
    pub fails: bool,
    /// `error CODE at L:C` / `warning CODE at L:C` lines, in source order.
    pub diagnostics: Vec<String>,
    /// What a recipe that runs printed (`printed`, then `| ` lines); `None`
    /// in a snapshot written before output was recorded (not compared).
    pub printed: Option<Vec<String>>,
    /// An expected failure's diagnostics as rendered without colour
    /// (`rendered`, then `| ` lines); `None` as for `printed`.
    pub rendered: Option<Vec<String>>,
    /// Blocks in definition order: name and (key, value) figures.
    pub blocks: Vec<(String, Vec<(String, String)>)>,
    /// Written files, sorted by relative path.
    pub files: Vec<FileEntry>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileEntry {
    pub name: String,
    pub size: u64,
    pub hash: String,
}

impl Snapshot {
    pub fn render(&self) -> String {
        let mut s = String::new();
        s.push_str(HEADER);
        s.push('\n');
        let _ = writeln!(s, "tolerance {}", fmt_tol(self.tolerance));
        if self.fails {
            s.push_str("fails\n");
        }
        for d in &self.diagnostics {
            let _ = writeln!(s, "{d}");
        }
        for (marker, lines) in [("printed", &self.printed), ("rendered", &self.rendered)] {
            let Some(lines) = lines else { continue };
            let _ = writeln!(s, "{marker}");
            for l in lines {
                if l.is_empty() {
                    s.push_str("|\n");
                } else {
                    let _ = writeln!(s, "| {l}");
                }
            }
        }
        for (name, figs) in &self.blocks {
            let _ = writeln!(s, "block {name}");
            for (k, v) in figs {
                let _ = writeln!(s, "  {k} {v}");
            }
        }
        for f in &self.files {
            let _ = writeln!(s, "file {} {} {}", f.name, f.size, f.hash);
        }
        s
    }

    pub fn parse(text: &str) -> Result<Snapshot, String> {
        let mut snap = Snapshot {
            tolerance: DEFAULT_TOLERANCE,
            fails: false,
            diagnostics: vec![],
            printed: None,
            rendered: None,
            blocks: vec![],
            files: vec![],
        };
        // the section that indented (`block`) or `| ` (`printed`,
        // `rendered`) lines continue
        #[derive(PartialEq)]
        enum In {
            Nothing,
            Block,
            Printed,
            Rendered,
        }
        let mut within = In::Nothing;
        for (i, raw) in text.lines().enumerate() {
            let lineno = i + 1;
            if let Some(rest) = raw.strip_prefix('|') {
                // text as printed: not trimmed, one space after `|` dropped
                let rest = rest.strip_suffix('\r').unwrap_or(rest);
                let rest = rest.strip_prefix(' ').unwrap_or(rest).to_string();
                let lines = match within {
                    In::Printed => snap.printed.as_mut(),
                    In::Rendered => snap.rendered.as_mut(),
                    _ => None,
                };
                let Some(lines) = lines else {
                    return Err(format!(
                        "line {lineno}: `|` line outside `printed` or `rendered`"
                    ));
                };
                lines.push(rest);
                continue;
            }
            let line = raw.trim_end();
            if line.trim().is_empty() || line.trim_start().starts_with('#') {
                continue;
            }
            let indented = line.starts_with(' ') || line.starts_with('\t');
            let line = line.trim_start();
            let (head, rest) = line.split_once(' ').unwrap_or((line, ""));
            if indented {
                let Some((_, figs)) = snap.blocks.last_mut().filter(|_| within == In::Block) else {
                    return Err(format!("line {lineno}: indented line outside a block"));
                };
                let (key, value) = split_key(line);
                figs.push((key, value));
                continue;
            }
            within = In::Nothing;
            match head {
                "tolerance" => {
                    snap.tolerance = rest
                        .trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|t| t.is_finite() && *t >= 0.0)
                        .ok_or_else(|| {
                            format!("line {lineno}: tolerance must be a number >= 0, got {rest:?}")
                        })?;
                }
                "fails" => snap.fails = true,
                "printed" if rest.trim().is_empty() => {
                    snap.printed = Some(vec![]);
                    within = In::Printed;
                }
                "rendered" if rest.trim().is_empty() => {
                    snap.rendered = Some(vec![]);
                    within = In::Rendered;
                }
                "error" | "warning" => snap.diagnostics.push(line.to_string()),
                "block" if !rest.trim().is_empty() => {
                    snap.blocks.push((rest.trim().to_string(), vec![]));
                    within = In::Block;
                }
                "file" => {
                    let mut parts = rest.rsplitn(3, ' ');
                    let hash = parts.next().unwrap_or_default();
                    let size = parts.next().and_then(|s| s.parse::<u64>().ok());
                    let name = parts.next().unwrap_or_default();
                    match size {
                        Some(size) if !name.is_empty() && !hash.is_empty() => {
                            snap.files.push(FileEntry {
                                name: name.to_string(),
                                size,
                                hash: hash.to_string(),
                            })
                        }
                        _ => {
                            return Err(format!(
                                "line {lineno}: expected `file NAME SIZE HASH`, got {line:?}"
                            ))
                        }
                    }
                }
                _ => return Err(format!("line {lineno}: cannot read {line:?}")),
            }
        }
        Ok(snap)
    }
}

/// Figure key: the first word, or the first two for `singular NAME`.
fn split_key(line: &str) -> (String, String) {
    let (k, rest) = line.split_once(' ').unwrap_or((line, ""));
    if k == "singular" {
        let (name, rest2) = rest.split_once(' ').unwrap_or((rest, ""));
        (format!("singular {name}"), rest2.to_string())
    } else {
        (k.to_string(), rest.to_string())
    }
}

fn fmt_tol(t: f64) -> String {
    format!("{t:e}")
}

/// Floats in shortest round-trip exponent form: always contain an `e`, so
/// the comparison can tell them from integers.
pub fn fmt_float(x: f64) -> String {
    format!("{x:e}")
}

fn fmt_point(p: crate::DVec2) -> String {
    format!("({}, {})", fmt_float(p.x), fmt_float(p.y))
}

fn fmt_ints(v: &[u32]) -> String {
    let parts: Vec<String> = v.iter().map(|n| n.to_string()).collect();
    format!("[{}]", parts.join(", "))
}

/// The figures of one built block.
pub fn block_figures(b: &Built) -> Vec<(String, String)> {
    let mut f: Vec<(String, String)> = Vec::new();
    let template = if b.template.name == "regular" {
        b.template.name.to_string()
    } else {
        format!("{} ({})", b.template.name, b.orientation)
    };
    f.push(("template".into(), template));
    f.push(("external".into(), fmt_ints(&b.external)));
    f.push(("internal".into(), fmt_ints(&b.internal)));
    f.push(("elements".into(), b.elements().to_string()));
    let nodes = b.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0);
    f.push(("nodes".into(), nodes.to_string()));
    f.push(("sub_blocks".into(), b.blocking.sub_blocks.len().to_string()));
    f.push((
        "block_vertices".into(),
        b.blocking.vertices.len().to_string(),
    ));
    for (v, val, p) in b.singular() {
        f.push((
            format!("singular {}", b.blocking.vertex(v).name),
            format!("{val} {}", fmt_point(p)),
        ));
    }
    if let Some(q) = b.quality {
        f.push((
            "min_block_angle_deg".into(),
            fmt_float(q.min_block_angle_deg),
        ));
        f.push((
            "min_element_angle_deg".into(),
            fmt_float(q.min_element_angle_deg),
        ));
        f.push((
            "max_element_angle_deg".into(),
            fmt_float(q.max_element_angle_deg),
        ));
        f.push((
            "min_scaled_jacobian".into(),
            fmt_float(q.min_scaled_jacobian),
        ));
    } else {
        f.push(("min_block_angle_deg".into(), fmt_float(b.min_block_angle)));
    }
    f
}

pub fn diagnostic_line(d: &Diagnostic, source: &str) -> String {
    let sev = match d.severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
    };
    match d.primary_span() {
        Some(sp) => {
            let (l, c) = diag::line_col(source, sp.start);
            format!("{sev} {} at {l}:{c}", d.code)
        }
        None => format!("{sev} {}", d.code),
    }
}

// ---------------------------------------------------------------- comparison

#[derive(Debug, Clone, PartialEq)]
pub(super) enum Tok<'a> {
    Text(&'a str),
    Int(&'a str),
    Float(&'a str, f64),
}

/// Splits a figure into text, integers and floats (numbers with an exponent
/// or `.`). A number starts at a digit (or a `-` before a digit) that does
/// not continue a word.
pub(super) fn tokens(s: &str) -> Vec<Tok<'_>> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut text_start = 0;
    while i < b.len() {
        let prev_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        let starts = !prev_word
            && (b[i].is_ascii_digit()
                || (b[i] == b'-' && i + 1 < b.len() && b[i + 1].is_ascii_digit()));
        if !starts {
            i += 1;
            continue;
        }
        let start = i;
        let mut j = i + 1;
        let mut is_float = false;
        while j < b.len() {
            let c = b[j];
            if c.is_ascii_digit() {
                j += 1;
            } else if c == b'.' {
                is_float = true;
                j += 1;
            } else if (c == b'e' || c == b'E')
                && j + 1 < b.len()
                && (b[j + 1].is_ascii_digit()
                    || (b[j + 1] == b'-' && j + 2 < b.len() && b[j + 2].is_ascii_digit()))
            {
                is_float = true;
                j += 2;
            } else {
                break;
            }
        }
        if text_start < start {
            out.push(Tok::Text(&s[text_start..start]));
        }
        let lit = &s[start..j];
        match lit.parse::<f64>() {
            Ok(x) if is_float => out.push(Tok::Float(lit, x)),
            _ => out.push(Tok::Int(lit)),
        }
        i = j;
        text_start = j;
    }
    if text_start < b.len() {
        out.push(Tok::Text(&s[text_start..]));
    }
    out
}

/// Whether two floats agree within `tol` relative, with an absolute floor of
/// `tol` for values near zero.
pub fn close(old: f64, new: f64, tol: f64) -> bool {
    if old == new {
        return true;
    }
    (old - new).abs() <= tol * old.abs().max(1.0)
}

/// `None` when the figures agree; else the largest relative change of a
/// float, if only floats differ (`Some(None)` for any other change).
pub(super) fn figure_differs(old: &str, new: &str, tol: f64) -> Option<Option<f64>> {
    if old == new {
        return None;
    }
    let (a, b) = (tokens(old), tokens(new));
    if a.len() != b.len() {
        return Some(None);
    }
    let mut worst: Option<f64> = None;
    let mut differs = false;
    for (x, y) in a.iter().zip(&b) {
        match (x, y) {
            (Tok::Float(_, p), Tok::Float(_, q)) => {
                if !close(*p, *q, tol) {
                    differs = true;
                    let rel = (p - q).abs() / p.abs().max(1.0);
                    worst = Some(worst.map_or(rel, |w: f64| w.max(rel)));
                }
            }
            _ if x == y => {}
            _ => return Some(None),
        }
    }
    if differs {
        Some(worst)
    } else {
        None
    }
}

/// Readable differences between the stored snapshot and what the recipe
/// produced now (comparison uses the stored tolerance).
pub fn compare(old: &Snapshot, new: &Snapshot) -> Vec<String> {
    let tol = old.tolerance;
    let mut out = Vec::new();
    match (old.fails, new.fails) {
        (true, false) => out.push("the recipe now runs; the snapshot expects it to fail".into()),
        (false, true) => out.push("the recipe now fails to run".into()),
        _ => {}
    }
    if old.diagnostics != new.diagnostics {
        for d in &old.diagnostics {
            if !new.diagnostics.contains(d) {
                out.push(format!("diagnostic no longer reported: {d}"));
            }
        }
        for d in &new.diagnostics {
            if !old.diagnostics.contains(d) {
                out.push(format!("new diagnostic: {d}"));
            }
        }
        if out.is_empty() {
            out.push("diagnostics reported in another order".into());
        }
    }
    for (what, old_lines, new_lines) in [
        ("printed", &old.printed, &new.printed),
        ("rendered", &old.rendered, &new.rendered),
    ] {
        // not recorded in the stored snapshot: not compared
        let Some(old_lines) = old_lines else { continue };
        let empty = Vec::new();
        let new_lines = new_lines.as_ref().unwrap_or(&empty);
        text_differences(what, old_lines, new_lines, &mut out);
    }
    for (name, old_figs) in &old.blocks {
        let Some((_, new_figs)) = new.blocks.iter().find(|(n, _)| n == name) else {
            out.push(format!("block {name}: no longer defined"));
            continue;
        };
        for (k, ov) in old_figs {
            match new_figs.iter().find(|(nk, _)| nk == k) {
                None => out.push(format!("block {name}: {k} {ov} → (absent)")),
                Some((_, nv)) => match figure_differs(ov, nv, tol) {
                    None => {}
                    Some(None) => out.push(format!("block {name}: {k} {ov} → {nv}")),
                    Some(Some(rel)) => out.push(format!(
                        "block {name}: {k} {ov} → {nv} (relative change {rel:.1e} > tolerance {})",
                        fmt_tol(tol)
                    )),
                },
            }
        }
        for (k, nv) in new_figs {
            if !old_figs.iter().any(|(ok, _)| ok == k) {
                out.push(format!("block {name}: {k} (absent) → {nv}"));
            }
        }
    }
    for (name, _) in &new.blocks {
        if !old.blocks.iter().any(|(n, _)| n == name) {
            out.push(format!("block {name}: new block"));
        }
    }
    for f in &old.files {
        match new.files.iter().find(|n| n.name == f.name) {
            None => out.push(format!("file {}: no longer written", f.name)),
            Some(n) if n.hash != f.hash || n.size != f.size => out.push(format!(
                "file {}: hash changed (size {} → {})",
                f.name, f.size, n.size
            )),
            Some(_) => {}
        }
    }
    for n in &new.files {
        if !old.files.iter().any(|f| f.name == n.name) {
            out.push(format!("file {}: new file", n.name));
        }
    }
    out
}

/// The first few lines where recorded text (`printed`, `rendered`) differs,
/// and a changed line count.
fn text_differences(what: &str, old: &[String], new: &[String], out: &mut Vec<String>) {
    const SHOWN: usize = 3;
    let mut shown = 0;
    for k in 0..old.len().max(new.len()) {
        let (o, n) = (old.get(k), new.get(k));
        if o == n {
            continue;
        }
        if shown == SHOWN {
            out.push(format!("{what}: more lines differ"));
            break;
        }
        let side = |l: Option<&String>| l.map_or("(absent)".to_string(), |l| format!("{l:?}"));
        out.push(format!("{what} line {}: {} → {}", k + 1, side(o), side(n)));
        shown += 1;
    }
    if old.len() != new.len() {
        out.push(format!("{what}: {} lines → {}", old.len(), new.len()));
    }
}
