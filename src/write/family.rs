//! A template's variant family (paper §7, Figs. 10–13): CSV table, JSON,
//! and an SVG chart of quality and size against variant (like Fig. 13).

use crate::build::Family;
use std::io::{self, Write};
use std::path::Path;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FamilyFormat {
    Csv,
    Json,
    Svg,
}

impl FamilyFormat {
    pub fn from_path(path: &str) -> Option<FamilyFormat> {
        match Path::new(path)
            .extension()?
            .to_str()?
            .to_ascii_lowercase()
            .as_str()
        {
            "csv" => Some(FamilyFormat::Csv),
            "json" => Some(FamilyFormat::Json),
            "svg" => Some(FamilyFormat::Svg),
            _ => None,
        }
    }
}

pub fn write(w: &mut dyn Write, kind: FamilyFormat, f: &Family) -> io::Result<()> {
    match kind {
        FamilyFormat::Csv => csv(w, f),
        FamilyFormat::Json => {
            serde_json::to_writer_pretty(&mut *w, f).map_err(io::Error::other)?;
            writeln!(w)
        }
        FamilyFormat::Svg => chart(w, f),
    }
}

fn opt(x: Option<f64>) -> String {
    x.map(|v| format!("{v:?}")).unwrap_or_default()
}

fn csv(w: &mut dyn Write, f: &Family) -> io::Result<()> {
    write!(w, "variant")?;
    for p in &f.params {
        write!(w, ",{p}")?;
    }
    writeln!(
        w,
        ",min_block_angle_deg,min_element_angle_deg,max_element_angle_deg,elements,size_ratio"
    )?;
    for (i, v) in f.variants.iter().enumerate() {
        write!(w, "{}", i + 1)?;
        for n in &v.internal {
            write!(w, ",{n}")?;
        }
        writeln!(
            w,
            ",{},{},{},{},{:?}",
            opt(v.min_block_angle_deg),
            opt(v.min_element_angle_deg),
            opt(v.max_element_angle_deg),
            v.elements,
            v.size_ratio
        )?;
    }
    Ok(())
}

/// Min block angle (left axis, degrees) and size ratio (right axis)
/// against variant number.
fn chart(w: &mut dyn Write, f: &Family) -> io::Result<()> {
    let c = Chart::of(f);
    let (width, height) = (c.width, c.height);
    writeln!(
        w,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">"#
    )?;
    writeln!(
        w,
        r#"<rect width="{width}" height="{height}" fill="white"/>"#
    )?;
    writeln!(
        w,
        r#"<text x="{:.1}" y="22" text-anchor="middle" font-size="14">{} on block {}, N = {:?}: {}</text>"#,
        width / 2.0,
        f.template,
        f.block,
        f.external,
        crate::fmt::count(f.variants.len(), "variant", "variants")
    )?;
    c.write_axes(w)?;
    c.write_curves(w, f)?;
    writeln!(w, "</svg>")
}

/// The chart's frame: size, margins (left, right, top, bottom), plot area
/// and the scales of its two axes.
struct Chart {
    width: f64,
    height: f64,
    l: f64,
    t: f64,
    pw: f64,
    ph: f64,
    n: usize,
    angle_max: f64,
    size_max: f64,
}

impl Chart {
    fn of(f: &Family) -> Chart {
        let (width, height) = (760.0, 380.0);
        let (l, r, t, b) = (60.0, 60.0, 40.0, 50.0);
        Chart {
            width,
            height,
            l,
            t,
            pw: width - l - r,
            ph: height - t - b,
            n: f.variants.len().max(1),
            angle_max: 90.0,
            size_max: f.variants.iter().map(|v| v.size_ratio).fold(1.0, f64::max),
        }
    }

    /// x of variant `i` (one variant sits in the middle).
    fn x(&self, i: usize) -> f64 {
        self.l
            + if self.n == 1 {
                self.pw / 2.0
            } else {
                self.pw * i as f64 / (self.n - 1) as f64
            }
    }

    /// y of a min block angle (left axis).
    fn ya(&self, a: f64) -> f64 {
        self.t + self.ph * (1.0 - (a / self.angle_max).clamp(0.0, 1.0))
    }

    /// y of a size ratio (right axis).
    fn ys(&self, s: f64) -> f64 {
        self.t + self.ph * (1.0 - (s / self.size_max).clamp(0.0, 1.0))
    }

    /// Grid lines, both axes' ticks, the frame and the axis titles.
    fn write_axes(&self, w: &mut dyn Write) -> io::Result<()> {
        let (l, t, pw, ph) = (self.l, self.t, self.pw, self.ph);
        let (width, height) = (self.width, self.height);
        for k in 0..=6 {
            let a = self.angle_max * k as f64 / 6.0;
            let y = self.ya(a);
            writeln!(
                w,
                r##"<line x1="{l:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/>"##,
                l + pw
            )?;
            writeln!(
                w,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{a:.0}°</text>"#,
                l - 6.0,
                y + 4.0
            )?;
            let s = self.size_max * k as f64 / 6.0;
            writeln!(
                w,
                r#"<text x="{:.1}" y="{:.1}">{s:.2}</text>"#,
                l + pw + 6.0,
                self.ys(s) + 4.0
            )?;
        }
        writeln!(
            w,
            r#"<rect x="{l:.1}" y="{t:.1}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="black"/>"#
        )?;
        writeln!(
            w,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">variant</text>"#,
            l + pw / 2.0,
            height - 12.0
        )?;
        writeln!(
            w,
            r##"<text x="14" y="{:.1}" transform="rotate(-90 14 {:.1})" text-anchor="middle" fill="#1f5fbf">min block angle at singularities</text>"##,
            t + ph / 2.0,
            t + ph / 2.0
        )?;
        writeln!(
            w,
            r##"<text x="{:.1}" y="{:.1}" transform="rotate(90 {:.1} {:.1})" text-anchor="middle" fill="#c0392b">size = n_transition / n_regular</text>"##,
            width - 12.0,
            t + ph / 2.0,
            width - 12.0,
            t + ph / 2.0
        )
    }

    /// The angle and size curves, and the best and worst variants marked.
    fn write_curves(&self, w: &mut dyn Write, f: &Family) -> io::Result<()> {
        let mut angle_path = String::new();
        let mut size_path = String::new();
        for (i, v) in f.variants.iter().enumerate() {
            if let Some(a) = v.min_block_angle_deg {
                angle_path.push_str(&format!(
                    "{}{:.2},{:.2} ",
                    if angle_path.is_empty() { "M" } else { "L" },
                    self.x(i),
                    self.ya(a)
                ));
            }
            size_path.push_str(&format!(
                "{}{:.2},{:.2} ",
                if i == 0 { "M" } else { "L" },
                self.x(i),
                self.ys(v.size_ratio)
            ));
        }
        writeln!(
            w,
            r##"<path d="{}" fill="none" stroke="#1f5fbf" stroke-width="1.5"/>"##,
            angle_path.trim_end()
        )?;
        writeln!(
            w,
            r##"<path d="{}" fill="none" stroke="#c0392b" stroke-width="1.5"/>"##,
            size_path.trim_end()
        )?;
        for (label, idx, colour) in [("best", f.best, "#1a7f37"), ("worst", f.worst, "#8e44ad")] {
            if let Some(i) = idx {
                if let Some(a) = f.variants[i].min_block_angle_deg {
                    writeln!(
                        w,
                        r#"<circle cx="{:.2}" cy="{:.2}" r="4" fill="{colour}"/><text x="{:.2}" y="{:.2}" fill="{colour}">{label} #{} ({a:.1}°)</text>"#,
                        self.x(i),
                        self.ya(a),
                        self.x(i) + 6.0,
                        self.ya(a) - 6.0,
                        i + 1
                    )?;
                }
            }
        }
        Ok(())
    }
}
