//! SVG picture (`.svg`) in the style of a paper figure: the fine mesh in
//! thin grey lines, sub-block outlines thick (following the boundary
//! curves), each blocking edge labelled with its division number, block
//! vertices labelled with their names, singular vertices marked by valence
//! (filled circle = 3, filled square = 5, diamond = any other), regular block
//! vertices as small open circles, and a legend. Scaled to fit 800 px wide,
//! y up, coordinates with two decimals (deterministic).

use super::view::{Cells, MeshView, Quads};
use crate::blocking::{edge_key, EdgeKey};
use crate::mesh::Mesh;
use glam::DVec2;
use std::collections::{BTreeMap, BTreeSet};
use std::io::{self, Write};

/// `x` with two decimals, as `{:.2}` writes it, `-0.00` as `0.00`.
fn f(x: f64) -> String {
    let s = fixed(x, 2);
    if s == "-0.00" {
        "0.00".to_string()
    } else {
        s
    }
}

/// `x` with `d` decimals (at most 6), the same text as `format!("{x:.d$}")`.
/// The exact formatting is slow (a picture has a million numbers), so the
/// common case rounds x·10^d to an integer; a value within 1e-6 of a tie
/// (where the product's rounding error could decide) takes the formatter.
pub(crate) fn fixed(x: f64, d: usize) -> String {
    const SCALE: [f64; 7] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6];
    let Some(&scale) = SCALE.get(d) else {
        return format!("{x:.d$}");
    };
    let y = x * scale;
    if y.abs() < 1e15 && ((y - y.trunc()).abs() - 0.5).abs() > 1e-6 {
        let n = y.round() as i64;
        let sign = if n < 0 || (n == 0 && x.is_sign_negative()) {
            "-"
        } else {
            ""
        };
        let n = n.unsigned_abs();
        let unit = scale as u64;
        return if d == 0 {
            format!("{sign}{n}")
        } else {
            format!("{sign}{}.{:0d$}", n / unit, n % unit)
        };
    }
    format!("{x:.d$}")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The picture's width in pixels unless `width = …` asks otherwise.
pub const WIDTH: f64 = 800.0;

/// What a picture shows (`write B "x.svg" width = 1600, labels = false,
/// colour = "quality", elements = true`; also `.png`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PictureOptions {
    /// Pixels across.
    pub width: f64,
    /// Division numbers and block-vertex names.
    pub labels: bool,
    pub colour: Colour,
    /// Every element line (`Some(true)`, as `full`), none (`Some(false)`),
    /// or up to [`MAX_DRAWN_ELEMENTS`] elements (`None`).
    pub elements: Option<bool>,
}

impl Default for PictureOptions {
    fn default() -> Self {
        PictureOptions {
            width: WIDTH,
            labels: true,
            colour: Colour::None,
            elements: None,
        }
    }
}

/// How the elements are filled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Colour {
    None,
    /// By the element's scaled Jacobian: red at 0 (or below), yellow at
    /// 0.5, blue at 1.
    Quality,
    /// One colour per sub-block.
    SubBlock,
}

impl Colour {
    /// The words `colour = "…"` takes.
    pub const WORDS: &'static [&'static str] = &["none", "quality", "sub_block"];

    pub fn from_word(w: &str) -> Option<Colour> {
        match w {
            "none" => Some(Colour::None),
            "quality" => Some(Colour::Quality),
            "sub_block" => Some(Colour::SubBlock),
            _ => None,
        }
    }
}

/// The smallest and largest `width = …`.
pub const WIDTH_RANGE: (f64, f64) = (200.0, 16000.0);
const MARGIN: f64 = 50.0;
const LEGEND: f64 = 40.0;

/// Past this many elements the picture draws the blocking (outlines along
/// the fine nodes, labels) without the element lines, and says so: a
/// million lines make a file no viewer shows usefully. `full` draws all.
pub const MAX_DRAWN_ELEMENTS: usize = 20_000;

/// The picture's colour of an element with scaled Jacobian `sj` (see
/// [`Colour::Quality`]).
pub fn quality_colour(sj: f64) -> (u8, u8, u8) {
    let stops = [
        (0.0, (215.0, 48.0, 39.0)),
        (0.5, (254.0, 224.0, 139.0)),
        (1.0, (69.0, 117.0, 180.0)),
    ];
    let t = if sj.is_finite() {
        sj.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (k, u) = if t <= 0.5 {
        (0, t / 0.5)
    } else {
        (1, (t - 0.5) / 0.5)
    };
    let ((_, a), (_, b)) = (stops[k], stops[k + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * u).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Light colours for sub-blocks, in turn.
const SUB_BLOCK_COLOURS: [&str; 8] = [
    "#a6cee3", "#b2df8a", "#fb9a99", "#fdbf6f", "#cab2d6", "#ffff99", "#8dd3c7", "#fccde5",
];

/// The picture of a 2D mesh; hex meshes have none.
pub fn write_svg(w: &mut dyn Write, v: &MeshView, full: bool) -> io::Result<()> {
    let Cells::Quads(q) = &v.cells else {
        return Err(io::Error::other("the SVG writer draws 2D blocks only"));
    };
    let m = q.mesh;
    let pic = v.picture;
    let draw_elements = match (full, pic.elements) {
        (true, _) | (_, Some(true)) => true,
        (_, Some(false)) => false,
        _ => m.cells.len() <= MAX_DRAWN_ELEMENTS,
    };
    let fr = Frame::of(&m.nodes, pic.width);

    writeln!(
        w,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"Helvetica, Arial, sans-serif\">",
        f(fr.width),
        f(fr.height),
        f(fr.width),
        f(fr.height)
    )?;
    writeln!(w, "<title>blkmesh block {}</title>", esc(v.name))?;
    writeln!(w, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>")?;
    // a fill is one polygon per element: drawn when the elements are
    let filled = draw_elements && pic.colour != Colour::None;
    if filled {
        write_fill(w, m, &fr, pic.colour)?;
    }
    write_mesh_lines(w, m, &fr, draw_elements)?;
    let mut edges = write_outlines(w, m, &fr)?;
    if pic.labels {
        name_divisions(&mut edges, m, v);
        write_divisions(w, m, &fr, &edges)?;
    }
    write_vertices(w, q, &fr, pic.labels)?;
    let note = Note {
        drawn: draw_elements,
        asked_off: pic.elements == Some(false),
        colour: pic.colour,
        filled,
        labels: pic.labels,
    };
    write_legend(w, m, &fr, note)?;
    writeln!(w, "</svg>")?;
    Ok(())
}

/// The picture's size and its map from mesh coordinates to pixels
/// (scaled to fit [`WIDTH`], y up).
struct Frame {
    lo: DVec2,
    hi: DVec2,
    scale: f64,
    width: f64,
    height: f64,
}

impl Frame {
    fn of(nodes: &[DVec2], width: f64) -> Frame {
        let (lo, hi) = nodes.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let (lo, hi) = if lo.x <= hi.x {
            (lo, hi)
        } else {
            (DVec2::ZERO, DVec2::ONE)
        };
        let ext = (hi - lo).max(DVec2::splat(1e-300));
        let scale = (width - 2.0 * MARGIN) / ext.x.max(ext.y);
        Frame {
            lo,
            hi,
            scale,
            // (less a rounding error: the asked width, not one pixel more)
            height: (ext.y * scale + 2.0 * MARGIN + LEGEND - 1e-6).ceil(),
            width: (ext.x * scale + 2.0 * MARGIN - 1e-6).ceil().max(420.0),
        }
    }

    fn tx(&self, p: DVec2) -> (f64, f64) {
        (
            MARGIN + (p.x - self.lo.x) * self.scale,
            MARGIN + (self.hi.y - p.y) * self.scale,
        )
    }

    fn node(&self, m: &Mesh, n: u32) -> (f64, f64) {
        self.tx(m.nodes[n as usize])
    }

    /// The `points` of a polygon through mesh nodes.
    fn points(&self, m: &Mesh, nodes: &[u32]) -> String {
        let pts: Vec<String> = nodes
            .iter()
            .map(|&n| {
                let p = self.node(m, n);
                format!("{},{}", f(p.0), f(p.1))
            })
            .collect();
        pts.join(" ")
    }
}

/// The elements of a picture for `blk serve`'s hover and colouring: each
/// quad's corners in the picture's own coordinates (its `viewBox`), its
/// quality and sub-block. Sent beside the SVG (as data, not thousands of
/// hidden polygons, which cost the browser half its redraw); up to
/// [`MAX_DRAWN_ELEMENTS`] elements, else none.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PictureCells {
    /// x, y of the 4 corners of each element (8 numbers), in pixels.
    pub corners: Vec<f32>,
    /// Scaled Jacobian, smallest and largest corner angle (degrees).
    pub quality: Vec<[f32; 3]>,
    /// Index into `sub_blocks` of each element.
    pub sub_block: Vec<u32>,
    pub sub_blocks: Vec<String>,
}

/// [`PictureCells`] of a 2D view, in the frame `write_svg` draws it in.
pub fn picture_cells(v: &MeshView) -> Option<PictureCells> {
    let Cells::Quads(q) = &v.cells else {
        return None;
    };
    let m = q.mesh;
    if m.cells.len() > MAX_DRAWN_ELEMENTS {
        return None;
    }
    let fr = Frame::of(&m.nodes, v.picture.width);
    let mut out = PictureCells {
        corners: Vec::with_capacity(8 * m.cells.len()),
        quality: Vec::with_capacity(m.cells.len()),
        sub_block: m.cell_sub_block(),
        sub_blocks: m.grids.iter().map(|g| g.name.clone()).collect(),
    };
    for cell in &m.cells {
        let p = cell.map(|n| m.nodes[n as usize]);
        for &n in cell {
            let (x, y) = fr.node(m, n);
            out.corners.extend([x as f32, y as f32]);
        }
        let (lo, hi) = crate::quality::corner_angles(p)
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        out.quality.push([
            crate::quality::scaled_jacobian(p) as f32,
            lo as f32,
            hi as f32,
        ]);
    }
    Some(out)
}

/// Every element filled by its quality or its sub-block, under the lines.
fn write_fill(w: &mut dyn Write, m: &Mesh, fr: &Frame, colour: Colour) -> io::Result<()> {
    let sub_block = m.cell_sub_block();
    writeln!(w, "<g id=\"fill\" stroke=\"none\">")?;
    for (c, cell) in m.cells.iter().enumerate() {
        let fill = match colour {
            Colour::Quality => {
                let (r, g, b) = quality_colour(crate::quality::scaled_jacobian(
                    cell.map(|n| m.nodes[n as usize]),
                ));
                format!("#{r:02x}{g:02x}{b:02x}")
            }
            _ => {
                let s = sub_block.get(c).copied().unwrap_or(0) as usize;
                SUB_BLOCK_COLOURS[s % SUB_BLOCK_COLOURS.len()].to_string()
            }
        };
        writeln!(
            w,
            "<polygon points=\"{}\" fill=\"{fill}\"/>",
            fr.points(m, cell)
        )?;
    }
    writeln!(w, "</g>")
}

/// The fine mesh: every cell side once (none past the element limit).
fn write_mesh_lines(w: &mut dyn Write, m: &Mesh, fr: &Frame, draw: bool) -> io::Result<()> {
    let mut sides = BTreeSet::new();
    for c in m.cells.iter().filter(|_| draw) {
        for k in 0..4 {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            sides.insert((a.min(b), a.max(b)));
        }
    }
    writeln!(
        w,
        "<g id=\"mesh\" stroke=\"#8c8c8c\" stroke-width=\"0.6\" fill=\"none\">"
    )?;
    // one path of `M x y L x y` segments, a line of text per 64 sides:
    // a browser parses and styles one element where it would style
    // thousands of `<line>`s (the page of `blk serve` redraws on every key)
    if !sides.is_empty() {
        write!(w, "<path d=\"")?;
        for (k, &(a, b)) in sides.iter().enumerate() {
            let (pa, pb) = (fr.node(m, a), fr.node(m, b));
            if k > 0 {
                w.write_all(if k % 64 == 0 { b"\n" } else { b" " })?;
            }
            write!(w, "M{} {}L{} {}", f(pa.0), f(pa.1), f(pb.0), f(pb.1))?;
        }
        writeln!(w, "\"/>")?;
    }
    writeln!(w, "</g>")
}

/// Each blocking edge: its fine nodes (first occurrence), division number
/// and label.
type EdgeNodes = BTreeMap<EdgeKey, (Vec<u32>, u32, String)>;

/// A single refined block's picture names its numbers: `n2 = 1` on every
/// sub-block edge of the template's internal number n2 (docs/templates.md
/// is drawn this way). Networks keep the plain numbers.
fn name_divisions(edges: &mut EdgeNodes, m: &Mesh, v: &MeshView) {
    let t = match crate::template::find(v.template) {
        Some(t) => t,
        None if v.template == "midpoint" && v.internal.len() >= 3 => {
            crate::template::midpoint(v.internal.len())
        }
        None => return,
    };
    if v.internal.len() != t.params.len() {
        return;
    }
    for g in &m.grids {
        let Some(sb) = t.sub_blocks.iter().find(|s| s.name == g.name) else {
            continue;
        };
        for k in 0..4 {
            let param = sb.dims[k % 2];
            // the grid's side must carry that number (a mirrored
            // orientation may swap the sides)
            if v.internal.get(param) != Some(&g.dims[k % 2]) {
                continue;
            }
            let key = edge_key(g.corners[k], g.corners[(k + 1) % 4]);
            if let Some(e) = edges.get_mut(&key) {
                e.2 = format!("{} = {}", t.params[param], e.1);
            }
        }
    }
}

/// Sub-block outlines along their fine nodes; returns the blocking edges.
fn write_outlines(w: &mut dyn Write, m: &Mesh, fr: &Frame) -> io::Result<EdgeNodes> {
    let mut edges = EdgeNodes::new();
    writeln!(
        w,
        "<g id=\"blocking\" stroke=\"black\" stroke-width=\"2.2\" fill=\"none\" stroke-linejoin=\"round\">"
    )?;
    for g in &m.grids {
        let [a, b] = g.dims;
        let mut ring: Vec<u32> = Vec::new();
        let sides: [Vec<u32>; 4] = [
            (0..=a).map(|i| g.node(i, 0)).collect(),
            (0..=b).map(|j| g.node(a, j)).collect(),
            (0..=a).rev().map(|i| g.node(i, b)).collect(),
            (0..=b).rev().map(|j| g.node(0, j)).collect(),
        ];
        for (k, side) in sides.iter().enumerate() {
            let key = edge_key(g.corners[k], g.corners[(k + 1) % 4]);
            edges
                .entry(key)
                .or_insert_with(|| (side.clone(), g.dims[k % 2], g.dims[k % 2].to_string()));
            ring.extend_from_slice(&side[..side.len() - 1]);
        }
        writeln!(
            w,
            "<polygon points=\"{}\"><title>{}</title></polygon>",
            fr.points(m, &ring),
            esc(&g.name)
        )?;
    }
    writeln!(w, "</g>")?;
    Ok(edges)
}

/// Division numbers at the middle of each blocking edge, pushed outward
/// from the picture's centre side.
fn write_divisions(w: &mut dyn Write, m: &Mesh, fr: &Frame, edges: &EdgeNodes) -> io::Result<()> {
    let pt = |n: u32| fr.node(m, n);
    let centre = fr.tx((fr.lo + fr.hi) * 0.5);
    writeln!(
        w,
        "<g id=\"divisions\" font-size=\"12\" fill=\"#1f4e9c\" text-anchor=\"middle\" dominant-baseline=\"central\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">"
    )?;
    for (nodes, _, label) in edges.values() {
        let k = nodes.len() / 2;
        let (p, q) = if nodes.len() % 2 == 1 {
            (pt(nodes[k]), pt(nodes[k]))
        } else {
            (pt(nodes[k - 1]), pt(nodes[k]))
        };
        let mid = ((p.0 + q.0) * 0.5, (p.1 + q.1) * 0.5);
        let (a, b) = (pt(nodes[0]), pt(nodes[nodes.len() - 1]));
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt().max(1e-9);
        let (mut nx, mut ny) = (-dy / len, dx / len);
        if (mid.0 - centre.0) * nx + (mid.1 - centre.1) * ny < 0.0 {
            nx = -nx;
            ny = -ny;
        }
        writeln!(
            w,
            "<text x=\"{}\" y=\"{}\">{}</text>",
            f(mid.0 + 9.0 * nx),
            f(mid.1 + 9.0 * ny),
            esc(label)
        )?;
    }
    writeln!(w, "</g>")
}

/// Block vertices: markers (singular ones by valence) and names.
fn write_vertices(w: &mut dyn Write, q: &Quads, fr: &Frame, names: bool) -> io::Result<()> {
    let mut val = q.blocking.valences();
    let mut singular: BTreeSet<u32> = BTreeSet::new();
    for (v, valence) in q.blocking.singular_valences() {
        val[v.0 as usize] = valence;
        singular.insert(v.0);
    }
    writeln!(w, "<g id=\"vertices\">")?;
    for (i, v) in q.blocking.vertices.iter().enumerate() {
        let Some(&p) = q.positions.get(i) else {
            continue;
        };
        let (x, y) = fr.tx(p);
        let valence = val.get(i).copied().unwrap_or(0);
        if singular.contains(&(i as u32)) {
            writeln!(w, "{}", marker(x, y, valence))?;
        } else {
            writeln!(
                w,
                "<circle cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"white\" stroke=\"black\" stroke-width=\"1.2\"/>",
                f(x),
                f(y)
            )?;
        }
        if names {
            writeln!(
                w,
                "<text x=\"{}\" y=\"{}\" font-size=\"11\" fill=\"#b00020\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">{}</text>",
                f(x + 6.0),
                f(y - 6.0),
                esc(&v.name)
            )?;
        }
    }
    writeln!(w, "</g>")
}

/// What the legend says beyond the markers.
struct Note {
    drawn: bool,
    /// `elements = false`: left out on request, not for size.
    asked_off: bool,
    colour: Colour,
    filled: bool,
    labels: bool,
}

/// The legend below the picture, and the note when element lines are left out.
fn write_legend(w: &mut dyn Write, m: &Mesh, fr: &Frame, note: Note) -> io::Result<()> {
    let drawn = note.drawn;
    let ly = fr.height - LEGEND * 0.5;
    writeln!(
        w,
        "<g id=\"legend\" font-size=\"12\" dominant-baseline=\"central\">"
    )?;
    let items = [
        (3, "3-valent singular vertex"),
        (5, "5-valent singular vertex"),
        (6, "other singular valence"),
    ];
    let mut x = MARGIN;
    for (valence, text) in items {
        writeln!(w, "{}", marker(x, ly, valence))?;
        writeln!(
            w,
            "<text x=\"{}\" y=\"{}\">{text}</text>",
            f(x + 10.0),
            f(ly)
        )?;
        x += 175.0;
    }
    if note.labels {
        writeln!(
            w,
            "<text x=\"{}\" y=\"{}\" fill=\"#1f4e9c\">n = divisions</text>",
            f(x),
            f(ly)
        )?;
    }
    if note.filled && note.colour == Colour::Quality {
        // the colour scale: scaled Jacobian 0 … 1
        let y = ly + 13.0;
        for k in 0..=10 {
            let (r, g, b) = quality_colour(k as f64 / 10.0);
            writeln!(
                w,
                "<rect x=\"{}\" y=\"{}\" width=\"8\" height=\"6\" fill=\"#{r:02x}{g:02x}{b:02x}\"/>",
                f(MARGIN + 8.0 * k as f64),
                f(y - 3.0)
            )?;
        }
        writeln!(
            w,
            "<text x=\"{}\" y=\"{}\" font-size=\"10\">colour: scaled Jacobian 0 (red) … 1 (blue)</text>",
            f(MARGIN + 96.0),
            f(y)
        )?;
    }
    if note.asked_off {
        writeln!(
            w,
            "<text x=\"{}\" y=\"{}\" fill=\"#8c1c1c\">{} elements: element lines not drawn (elements = false)</text>",
            f(MARGIN),
            f(MARGIN * 0.5),
            m.cells.len()
        )?;
    } else if !drawn {
        writeln!(
            w,
            "<text x=\"{}\" y=\"{}\" fill=\"#8c1c1c\">{} elements: element lines not drawn (more than {}; write … \"x.svg\" full draws them)</text>",
            f(MARGIN),
            f(MARGIN * 0.5),
            m.cells.len(),
            MAX_DRAWN_ELEMENTS
        )?;
    }
    writeln!(w, "</g>")
}

fn marker(x: f64, y: f64, valence: u32) -> String {
    match valence {
        3 => format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"5.5\" fill=\"black\"/>",
            f(x),
            f(y)
        ),
        5 => format!(
            "<rect x=\"{}\" y=\"{}\" width=\"10\" height=\"10\" fill=\"black\"/>",
            f(x - 5.0),
            f(y - 5.0)
        ),
        _ => format!(
            "<polygon points=\"{},{} {},{} {},{} {},{}\" fill=\"black\"/>",
            f(x),
            f(y - 7.0),
            f(x + 7.0),
            f(y),
            f(x),
            f(y + 7.0),
            f(x - 7.0),
            f(y)
        ),
    }
}

#[cfg(test)]
mod two_decimals {
    #[test]
    fn the_fast_path_writes_what_format_writes() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        for k in 0..400_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            let x = match k % 5 {
                0 => (u - 0.5) * 2000.0,
                1 => (u - 0.5) * 0.1,
                // ties and near-ties: n / 200, n / 2000
                2 => ((u * 4e5).round() - 2e5) / 200.0,
                3 => ((u * 4e5).round() - 2e5) / 2000.0,
                _ => (u - 0.5) * 1e7,
            };
            for d in 0..4 {
                assert_eq!(super::fixed(x, d), format!("{x:.d$}"), "{x:?} {d}");
            }
        }
        assert_eq!(super::fixed(-0.0001, 3), "-0.000");
        assert_eq!(super::f(-0.001), "0.00");
    }
}
