//! Surfaces to project onto (docs/curves.md, "Projection"): `circle` and
//! `plane` (a line) in 2D, `plane`, `sphere`, `cylinder` and STL files
//! (`surface("wall.stl")`) in 3D; `project(S)` as an edge mesh (the
//! straight edge projected, with any distribution) and `project(p, S)` as
//! the nearest point.

use super::*;
use crate::surface::{Surface, TriSurface};
use glam::DVec3;
use std::sync::Arc;

/// A point given in 2D or 3D: the point (z = 0 in 2D) and whether it was 2D.
fn any_point(v: &Value, sp: Span, what: &str) -> R<(DVec3, bool)> {
    match v {
        Value::Point(p) => Ok((p.extend(0.0), true)),
        Value::Point3(p) => Ok((*p, false)),
        other => Err(type_error(what, other, sp, "")),
    }
}

fn radius(s: &Session, a: &Args, at: usize) -> R<f64> {
    let (v, sp) = &a.pos[at];
    let r = s.number(v, *sp)?;
    if !(r.is_finite() && r > 0.0) {
        return Err(Diagnostic::error(
            codes::SURFACE,
            format!("a radius must be positive, found {}", fmt_num(r)),
        )
        .label(*sp, "not a positive radius")
        .help("give the radius as a positive number")
        .into());
    }
    Ok(r)
}

fn unit(v: DVec3, sp: Span, what: &str) -> R<DVec3> {
    let n = v.normalize_or_zero();
    if n == DVec3::ZERO || !n.is_finite() {
        return Err(
            Diagnostic::error(codes::SURFACE, format!("the {what} is zero"))
                .label(sp, format!("a zero {what}"))
                .help(format!("give a {what} with a length, e.g. (0, 0, 1)"))
                .into(),
        );
    }
    Ok(n)
}

/// `circle`, `plane`, `sphere`, `cylinder`.
pub(super) fn analytic(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&[])?;
    let surface = match a.name {
        "circle" => {
            a.arity(2, "circle((x, y), r)")?;
            let (v, sp) = &a.pos[0];
            let (centre, planar) = any_point(v, *sp, "a 2D centre (x, y)")?;
            if !planar {
                return Err(Diagnostic::error(codes::SURFACE, "a circle is 2D")
                    .label(*sp, "a 3D centre")
                    .help("in 3D project onto cylinder((x, y, z), axis, r) or sphere((x, y, z), r)")
                    .into());
            }
            Surface::Cylinder {
                point: centre,
                axis: DVec3::Z,
                radius: radius(s, a, 1)?,
                planar: true,
            }
        }
        "sphere" => {
            a.arity(2, "sphere((x, y, z), r)")?;
            let (v, sp) = &a.pos[0];
            let (centre, planar) = any_point(v, *sp, "a centre (x, y, z)")?;
            if planar {
                return Err(Diagnostic::error(codes::SURFACE, "a sphere is 3D")
                    .label(*sp, "a 2D centre")
                    .help("in 2D project onto circle((x, y), r)")
                    .into());
            }
            Surface::Sphere {
                centre,
                radius: radius(s, a, 1)?,
            }
        }
        "cylinder" => {
            a.arity(3, "cylinder((x, y, z), (ax, ay, az), r)")?;
            let (p, psp) = &a.pos[0];
            let (point, planar) = any_point(p, *psp, "a point of the axis (x, y, z)")?;
            let (d, dsp) = &a.pos[1];
            let (axis, axis_planar) = any_point(d, *dsp, "an axis direction (x, y, z)")?;
            if planar || axis_planar {
                return Err(Diagnostic::error(codes::SURFACE, "a cylinder is 3D")
                    .label(if planar { *psp } else { *dsp }, "a 2D point")
                    .help("in 2D project onto circle((x, y), r)")
                    .into());
            }
            Surface::Cylinder {
                point,
                axis: unit(axis, *dsp, "axis")?,
                radius: radius(s, a, 2)?,
                planar: false,
            }
        }
        _ => {
            a.arity(2, "plane((x, y, z), normal)")?;
            let (p, psp) = &a.pos[0];
            let (point, planar) = any_point(p, *psp, "a point of the plane")?;
            let (n, nsp) = &a.pos[1];
            let (normal, normal_planar) = any_point(n, *nsp, "a normal")?;
            if planar != normal_planar {
                return Err(Diagnostic::error(
                    codes::SURFACE,
                    "the plane's point and normal mix 2D and 3D",
                )
                .label(*nsp, "not the point's dimension")
                .help("give both as (x, y) (a line in 2D) or both as (x, y, z)")
                .into());
            }
            Surface::Plane {
                point,
                normal: unit(normal, *nsp, "normal")?,
                planar,
            }
        }
    };
    Ok(Value::Surface(surface))
}

/// `surface("wall.stl")`: the triangles of an STL file (relative to the
/// script's folder).
pub(super) fn stl(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&[])?;
    a.arity(1, "surface(\"wall.stl\")")?;
    let (v, sp) = &a.pos[0];
    let Value::Str(file) = v else {
        return Err(type_error("a file name in quotes", v, *sp, ""));
    };
    let path = s.options.source_dir.join(file);
    let t = TriSurface::read(&path, file).map_err(|e| -> Fail {
        Diagnostic::error(
            codes::SURFACE,
            format!("the surface file {}: {e}", path.display()),
        )
        .label(*sp, "this file")
        .help("give an STL file (ASCII or binary), relative to the script's folder")
        .into()
    })?;
    Ok(Value::Surface(Surface::Triangles(Arc::new(t))))
}

/// `project(S, …distribution)`: an edge mesh; `project(p, S)`: a point.
pub(super) fn project(s: &mut Session, a: &Args) -> R<Value> {
    if let [(p, psp), (Value::Surface(surface), _)] = &a.pos[..] {
        a.allow(&[])?;
        let (point, planar) = any_point(p, *psp, "a point")?;
        let q = surface.project(point).map_err(|e| -> Fail {
            Diagnostic::error(codes::PROJECTION, e.to_string())
                .label(*psp, "no nearest point")
                .help("move the point off the centre or axis")
                .into()
        })?;
        return Ok(if planar {
            Value::Point(q.truncate())
        } else {
            Value::Point3(q)
        });
    }
    let mut allowed: Vec<&str> = vec![];
    allowed.extend(edges::DISTRIBUTION);
    a.allow(&allowed)?;
    a.arity_positional(1, "project(S) or project(point, S)")?;
    let (v, sp) = &a.pos[0];
    let Value::Surface(surface) = v else {
        return Err(type_error(
            "a surface (circle, plane, sphere, cylinder, surface(\"….stl\"))",
            v,
            *sp,
            "",
        ));
    };
    let mut em = edges::distributed(s, a)?;
    em.shape = crate::edge_mesh::Shape::Projected(surface.clone());
    Ok(Value::EdgeMesh(em))
}
