//! Edge meshes: the shape of one block edge (straight, a circular arc, a
//! curve through points) and the distribution of its nodes (uniform,
//! geometric, by end cell sizes, multi-section, explicit) — docs/curves.md.

use super::*;
use crate::edge_mesh::sections::{self, Section};
use crate::edge_mesh::PathKind;
use glam::DVec3;

/// The named arguments that give a distribution, on every edge builtin.
pub(super) const DISTRIBUTION: &[&str] = &[
    "ratio",
    "nodes",
    "first",
    "last",
    "max_ratio",
    "expansion",
    "sections",
    "bump",
];

const GRADED_FORMS: &str = "graded(ratio = r), graded(first = h), graded(last = h), graded(first = h, last = h), graded(expansion = e), or sections([(length, cells, ratio), …]) for several sections";

/// Every edge-mesh builtin.
pub(super) fn edge_mesh(s: &mut Session, a: &Args) -> R<Value> {
    let mut em = EdgeMesh::default();
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        extra.iter().chain(DISTRIBUTION).copied().collect()
    };
    match a.name {
        "uniform" => {
            a.allow(&[])?;
            a.arity(0, "uniform()")?;
        }
        "nodes" => {
            a.allow(&[])?;
            a.arity(1, "nodes([0, 0.2, 0.5, 1])")?;
            let (v, sp) = &a.pos[0];
            em.distribution = explicit(s, v, *sp)?;
            return Ok(Value::EdgeMesh(em));
        }
        "line" => {
            a.allow(DISTRIBUTION)?;
            a.arity(0, "line(ratio = 2) or line(first = 0.01)")?;
        }
        "graded" => {
            a.allow(DISTRIBUTION)?;
            if a.pos.len() == 1 && !a.named.contains_key("ratio") {
                let (v, sp) = &a.pos[0];
                em.distribution = geometric(s, v, *sp)?;
                return Ok(Value::EdgeMesh(em));
            }
            if !a.pos.is_empty() {
                return Err(Diagnostic::error(
                    codes::ARITY,
                    format!(
                        "`graded` takes one ratio or named sizes, found {} values",
                        a.pos.len()
                    ),
                )
                .label(a.span, "too many values")
                .help(format!("write {GRADED_FORMS}"))
                .into());
            }
            if a.named.is_empty() {
                return Err(Diagnostic::error(codes::ARITY, "`graded` needs a grading")
                    .label(a.span, "no grading given")
                    .help(format!("write {GRADED_FORMS}"))
                    .into());
            }
        }
        "bump" => {
            a.allow(&[])?;
            a.arity(1, "bump(4)")?;
            let (v, sp) = &a.pos[0];
            let r = positive(s, v, *sp, "a ratio")?;
            em.distribution = Distribution::Sections(sections::normalise(&[
                Section {
                    length: 0.5,
                    cells: 0.5,
                    ratio: r,
                },
                Section {
                    length: 0.5,
                    cells: 0.5,
                    ratio: 1.0 / r,
                },
            ]));
            return Ok(Value::EdgeMesh(em));
        }
        "sections" => {
            a.allow(&[])?;
            a.arity(
                1,
                "sections([(0.2, 0.3, 4), (0.6, 0.4, 1), (0.2, 0.3, 0.25)])",
            )?;
            let (v, sp) = &a.pos[0];
            em.distribution = section_list(s, v, *sp)?;
            return Ok(Value::EdgeMesh(em));
        }
        "arc" => {
            a.allow(&with(&["through", "centre", "angle"]))?;
            em.shape = arc_shape(s, a)?;
        }
        _ => {
            a.allow(&with(&["points"]))?;
            em.shape = path_shape(s, a)?;
        }
    }
    em.distribution = distribution(s, a)?;
    Ok(Value::EdgeMesh(em))
}

/// A straight edge mesh with the distribution of the named arguments.
pub(super) fn distributed(s: &mut Session, a: &Args) -> R<EdgeMesh> {
    Ok(EdgeMesh {
        shape: Shape::Line,
        distribution: distribution(s, a)?,
    })
}

/// The distribution from the named arguments (uniform when none).
fn distribution(s: &mut Session, a: &Args) -> R<Distribution> {
    let given: Vec<&str> = DISTRIBUTION
        .iter()
        .copied()
        .filter(|k| a.named.contains_key(*k))
        .collect();
    let sized = given
        .iter()
        .all(|k| *k == "first" || *k == "last" || *k == "max_ratio");
    if given.len() > 1 && !sized {
        let (_, sp, _) = &a.named[given[1]];
        return Err(Diagnostic::error(
            codes::EDGE_MESH,
            format!(
                "`{}` and `{}` both give the edge's distribution",
                given[0], given[1]
            ),
        )
        .label(*sp, "a second distribution")
        .help("give one of ratio, nodes, expansion, sections, bump, or first and/or last")
        .into());
    }
    let get = |k: &str| a.named.get(k).map(|(v, sp, _)| (v.clone(), *sp));
    Ok(match given.first().copied() {
        None => Distribution::Uniform,
        Some("ratio") => {
            let (v, sp) = get("ratio").ok_or(Fail::Poisoned)?;
            geometric(s, &v, sp)?
        }
        Some("nodes") => {
            let (v, sp) = get("nodes").ok_or(Fail::Poisoned)?;
            explicit(s, &v, sp)?
        }
        Some("expansion") => {
            let (v, sp) = get("expansion").ok_or(Fail::Poisoned)?;
            Distribution::Expansion {
                factor: positive(s, &v, sp, "a cell-to-cell factor")?,
            }
        }
        Some("sections") => {
            let (v, sp) = get("sections").ok_or(Fail::Poisoned)?;
            section_list(s, &v, sp)?
        }
        Some("bump") => {
            let (v, sp) = get("bump").ok_or(Fail::Poisoned)?;
            let r = positive(s, &v, sp, "a ratio")?;
            Distribution::Sections(sections::normalise(&[
                Section {
                    length: 0.5,
                    cells: 0.5,
                    ratio: r,
                },
                Section {
                    length: 0.5,
                    cells: 0.5,
                    ratio: 1.0 / r,
                },
            ]))
        }
        Some(_) => {
            let size = |s: &mut Session, k: &str| -> R<Option<f64>> {
                match get(k) {
                    Some((v, sp)) => Ok(Some(positive(s, &v, sp, "a cell size")?)),
                    None => Ok(None),
                }
            };
            let max_ratio = match get("max_ratio") {
                Some((v, sp)) => {
                    let q = positive(s, &v, sp, "a ratio of neighbouring cells")?;
                    if q < 1.0 {
                        return Err(Diagnostic::error(
                            codes::EDGE_MESH,
                            format!("max_ratio = {} is below 1: no two neighbouring cells could differ", fmt_num(q)),
                        )
                        .label(sp, "below 1")
                        .help("max_ratio bounds the larger of two neighbouring cells over the smaller, e.g. 1.2")
                        .into());
                    }
                    Some(q)
                }
                None => None,
            };
            if !a.named.contains_key("first") && !a.named.contains_key("last") {
                let (_, sp, _) = &a.named["max_ratio"];
                return Err(Diagnostic::error(
                    codes::EDGE_MESH,
                    "`max_ratio` goes with a first or last cell size",
                )
                .label(*sp, "no size given")
                .help("write graded(first = 0.001, max_ratio = 1.2): the count then comes from the sizes")
                .into());
            }
            Distribution::Sized {
                first: size(s, "first")?,
                last: size(s, "last")?,
                max_ratio,
            }
        }
    })
}

fn positive(s: &mut Session, v: &Value, sp: Span, what: &str) -> R<f64> {
    let x = s.number(v, sp)?;
    if !(x.is_finite() && x > 0.0) {
        return Err(Diagnostic::error(
            codes::EDGE_MESH,
            format!("{what} must be positive, found {}", fmt_num(x)),
        )
        .label(sp, "not positive")
        .help(format!("give {what} greater than 0"))
        .into());
    }
    Ok(x)
}

/// `sections([(length, cells, ratio), …])`: blockMesh's multi-section
/// grading (fractions normalised to sum 1).
fn section_list(_: &mut Session, v: &Value, sp: Span) -> R<Distribution> {
    let bad = |found: &Value| {
        type_error(
            "a list of (length fraction, cell fraction, ratio) like [(0.2, 0.3, 4), (0.8, 0.7, 1)]",
            found,
            sp,
            "",
        )
    };
    let Value::List(items) = v else {
        return Err(bad(v));
    };
    if items.is_empty() {
        return Err(bad(v));
    }
    let mut out = vec![];
    for it in items {
        let Value::Point3(p) = it else {
            return Err(bad(it));
        };
        if !(p.x > 0.0 && p.y > 0.0 && p.z > 0.0 && p.is_finite()) {
            return Err(Diagnostic::error(
                codes::EDGE_MESH,
                format!(
                    "a section needs positive fractions and ratio, found ({}, {}, {})",
                    fmt_num(p.x),
                    fmt_num(p.y),
                    fmt_num(p.z)
                ),
            )
            .label(sp, "not a section")
            .help("each section is (fraction of the length, fraction of the cells, last / first cell)")
            .into());
        }
        out.push(Section {
            length: p.x,
            cells: p.y,
            ratio: p.z,
        });
    }
    Ok(Distribution::Sections(sections::normalise(&out)))
}

/// `arc((x, y))`, `arc(through = …)`, `arc(centre = …, angle = …)`.
fn arc_shape(s: &mut Session, a: &Args) -> R<Shape> {
    if let Some((v, sp, _)) = a.named.get("centre") {
        a.arity_positional(0, "arc(centre = (x, y))")?;
        let angle = match a.named.get("angle") {
            Some((v, sp, _)) => Some(s.number(v, *sp)?),
            None => None,
        };
        return Ok(match v {
            Value::Point3(c) => Shape::ArcCentre {
                centre: *c,
                angle,
                planar: false,
            },
            v => Shape::ArcCentre {
                centre: s.point(v, *sp)?.extend(0.0),
                angle,
                planar: true,
            },
        });
    }
    if let Some((_, _, ns)) = a.named.get("angle") {
        return Err(
            Diagnostic::error(codes::ARGUMENT, "`angle` goes with `centre`")
                .label(*ns, "no centre given")
                .help("write arc(centre = (x, y), angle = 90), or arc((x, y)) through a point")
                .into(),
        );
    }
    let (v, sp) = match a.named.get("through") {
        Some((v, sp, _)) => {
            a.arity_positional(0, "arc(through = (x, y))")?;
            (v.clone(), *sp)
        }
        None => {
            a.arity_positional(1, "arc((x, y))")?;
            a.pos[0].clone()
        }
    };
    Ok(match v {
        // 3D block edges: an arc through (x, y, z)
        Value::Point3(through) => Shape::Arc3 { through },
        v => Shape::Arc {
            through: s.point(&v, sp)?,
        },
    })
}

/// `polyline([…])`, `spline([…])`, `bspline([…])`, `foam_spline([…])`,
/// `foam_bspline([…])`: the points between the edge's corners.
fn path_shape(s: &mut Session, a: &Args) -> R<Shape> {
    let kind = match a.name {
        "polyline" => PathKind::Polyline,
        "spline" => PathKind::Spline,
        "bspline" => PathKind::BSpline,
        "foam_spline" => PathKind::FoamSpline,
        _ => PathKind::FoamBSpline,
    };
    let form = format!("{}([(x, y), …])", a.name);
    let (v, sp) = match a.named.get("points") {
        Some((v, sp, _)) => {
            a.arity_positional(0, &form)?;
            (v.clone(), *sp)
        }
        None => {
            a.arity_positional(1, &form)?;
            a.pos[0].clone()
        }
    };
    let (points, planar) = point_list(s, &v, sp)?;
    if points.is_empty() {
        return Err(Diagnostic::error(
            codes::EDGE_MESH,
            format!("`{}` needs at least one point between the corners", a.name),
        )
        .label(sp, "no points")
        .help(format!(
            "write {form}: the points the edge passes through between its corners"
        ))
        .into());
    }
    Ok(Shape::Path {
        kind,
        points,
        planar,
    })
}

/// A list of 2D or 3D points (all of one kind).
fn point_list(s: &mut Session, v: &Value, sp: Span) -> R<(Vec<DVec3>, bool)> {
    let Value::List(items) = v else {
        return Err(type_error(
            "a list of points like [(0.5, 0.1), (1, 0.2)]",
            v,
            sp,
            "",
        ));
    };
    let mut out = Vec::with_capacity(items.len());
    let planar = !matches!(items.first(), Some(Value::Point3(_)));
    for it in items {
        match (it, planar) {
            (Value::Point3(p), false) => out.push(*p),
            (it, true) if !matches!(it, Value::Point3(_)) => out.push(s.point(it, sp)?.extend(0.0)),
            (it, _) => {
                return Err(type_error(
                    if planar {
                        "2D points (x, y) like the first"
                    } else {
                        "3D points (x, y, z) like the first"
                    },
                    it,
                    sp,
                    "",
                ))
            }
        }
    }
    Ok((out, planar))
}

/// `points("file", from = i, to = j)`: the rows of a point file (columns
/// separated by spaces, tabs, commas or semicolons; `#` comments and a
/// header before the first row skipped), rows `from` to `to` (0-based,
/// inclusive; `from > to` reads them backwards).
pub(super) fn points(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&["from", "to"])?;
    a.arity_positional(1, "points(\"airfoil.dat\", from = 0, to = 80)")?;
    let (v, sp) = &a.pos[0];
    let Value::Str(file) = v else {
        return Err(type_error("a file name in quotes", v, *sp, ""));
    };
    let path = s.options.source_dir.join(file);
    let fail = |msg: String, help: &str| -> Fail {
        Diagnostic::error(codes::POINTS_FILE, msg)
            .label(*sp, "this file")
            .help(help.to_string())
            .into()
    };
    // a point file is text of at most the source size limit
    let bytes =
        crate::surface::read_capped(&path, crate::syntax::MAX_SOURCE_BYTES).map_err(|e| {
            let why = match e {
                crate::surface::Capped::Io(e) => e,
                crate::surface::Capped::TooLarge(n) => format!(
                    "it has {n} bytes, more than the {} read",
                    crate::syntax::MAX_SOURCE_BYTES
                ),
            };
            fail(
                format!("cannot read the point file {}: {why}", path.display()),
                "the file name is relative to the script's folder",
            )
        })?;
    let text = String::from_utf8(bytes).map_err(|_| {
        fail(
            format!("the point file {} is not text (UTF-8)", path.display()),
            "each row is x y or x y z, as text",
        )
    })?;
    let rows = parse_point_file(&text).map_err(|(line, msg)| {
        fail(
            // the name as written: the label already points at it in the script
            format!("`{file}`, line {line}: {msg}"),
            "each row is x y or x y z (separated by spaces, tabs, commas or semicolons); `#` starts a comment",
        )
    })?;
    let index = |k: &str, default: usize| -> R<usize> {
        match a.named.get(k) {
            None => Ok(default),
            Some((v, vsp, _)) => {
                let x = s.number(v, *vsp)?;
                if x.fract() != 0.0 || x < 0.0 || x as usize >= rows.len() {
                    return Err(Diagnostic::error(
                        codes::POINTS_FILE,
                        format!(
                            "`{k} = {}` is not a row of {} (rows 0 to {})",
                            fmt_num(x),
                            file,
                            rows.len() - 1
                        ),
                    )
                    .label(*vsp, "no such row")
                    .help(format!("give a whole number from 0 to {}", rows.len() - 1))
                    .into());
                }
                Ok(x as usize)
            }
        }
    };
    let from = index("from", 0)?;
    let to = index("to", rows.len() - 1)?;
    let pick: Vec<&Vec<f64>> = if from <= to {
        rows[from..=to].iter().collect()
    } else {
        rows[to..=from].iter().rev().collect()
    };
    Ok(Value::List(
        pick.into_iter()
            .map(|r| match r[..] {
                [x, y] => Value::Point(glam::DVec2::new(x, y)),
                [x, y, z] => Value::Point3(DVec3::new(x, y, z)),
                _ => Value::Point(glam::DVec2::ZERO),
            })
            .collect(),
    ))
}

/// Rows of 2 or 3 numbers; a line number (1-based) and message otherwise.
pub fn parse_point_file(text: &str) -> Result<Vec<Vec<f64>>, (usize, String)> {
    let mut rows: Vec<Vec<f64>> = vec![];
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line
            .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
            .filter(|f| !f.is_empty())
            .collect();
        let nums: Vec<Option<f64>> = fields
            .iter()
            .map(|f| f.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        if nums.iter().any(Option::is_none) {
            if rows.is_empty() {
                continue; // a header before the rows (an airfoil's name)
            }
            return Err((i + 1, format!("`{line}` is not a row of numbers")));
        }
        let row: Vec<f64> = nums.into_iter().flatten().collect();
        if !(2..=3).contains(&row.len()) {
            return Err((
                i + 1,
                format!("{} numbers; a row is x y or x y z", row.len()),
            ));
        }
        if let Some(first) = rows.first() {
            if first.len() != row.len() {
                return Err((
                    i + 1,
                    format!(
                        "{} numbers where the first row has {}",
                        row.len(),
                        first.len()
                    ),
                ));
            }
        }
        rows.push(row);
    }
    if rows.len() < 2 {
        return Err((
            text.lines().count().max(1),
            "fewer than 2 points in the file".into(),
        ));
    }
    Ok(rows)
}

fn geometric(s: &mut Session, v: &Value, sp: Span) -> R<Distribution> {
    let r = s.number(v, sp)?;
    if !(r.is_finite() && r > 0.0) {
        return Err(Diagnostic::error(
            codes::EDGE_MESH,
            format!("grading ratio must be positive, found {}", fmt_num(r)),
        )
        .label(sp, "not a positive ratio")
        .help("ratio = last cell length / first cell length, e.g. 2 or 0.5")
        .into());
    }
    Ok(Distribution::Geometric { ratio: r })
}

fn explicit(s: &mut Session, v: &Value, sp: Span) -> R<Distribution> {
    let Value::List(items) = v else {
        return Err(type_error(
            "a list of parameters like [0, 0.3, 1]",
            v,
            sp,
            "",
        ));
    };
    let mut ts = vec![];
    for it in items {
        ts.push(s.number(it, sp)?);
    }
    let ok =
        ts.first() == Some(&0.0) && ts.last() == Some(&1.0) && ts.windows(2).all(|w| w[1] > w[0]);
    if !ok {
        return Err(Diagnostic::error(
            codes::EDGE_MESH,
            "explicit node parameters must start at 0, end at 1 and increase strictly",
        )
        .label(sp, "not an increasing list from 0 to 1")
        .help("e.g. nodes([0, 0.1, 0.3, 0.6, 1]) for 4 divisions")
        .into());
    }
    Ok(Distribution::Explicit(ts))
}
