//! Block shapes: `quad`, `polygon` (2D corners), `box`, `hex` (3D corners).

use super::*;
use crate::build::solid;
use glam::DVec3;

pub(super) fn quad(s: &mut Session, a: &Args) -> R<Value> {
    a.arity(4, "quad((x0, y0), (x1, y1), (x2, y2), (x3, y3))")?;
    corners(s, a)
}

pub(super) fn polygon(s: &mut Session, a: &Args) -> R<Value> {
    if a.pos.len() < 3 {
        return Err(Diagnostic::error(
            codes::ARITY,
            format!("a polygon needs at least 3 corners, found {}", a.pos.len()),
        )
        .label(a.span, "too few corners")
        .help("write polygon((x0, y0), (x1, y1), (x2, y2), ...) counter-clockwise")
        .into());
    }
    if a.pos.len() > 32 {
        return Err(Diagnostic::error(
            codes::ARITY,
            format!("a polygon has at most 32 corners, found {}", a.pos.len()),
        )
        .label(a.span, "too many corners")
        .help("split the region into several blocks")
        .into());
    }
    corners(s, a)
}

/// The positional arguments as 2D corners (every bad one reported).
fn corners(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&[])?;
    let mut c = vec![DVec2::ZERO; a.pos.len()];
    let mut diags = vec![];
    for (k, (v, sp)) in a.pos.iter().enumerate() {
        match s.point(v, *sp) {
            Ok(p) => c[k] = p,
            Err(Fail::Diags(d)) => diags.extend(d),
            Err(p) => return Err(p),
        }
    }
    if !diags.is_empty() {
        return Err(Fail::Diags(diags));
    }
    Ok(Value::Shape(c))
}

pub(super) fn box_shape(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&[])?;
    a.arity_positional(2, "box((x0, y0, z0), (x1, y1, z1))")?;
    let p0 = s.point3(&a.pos[0].0, a.pos[0].1)?;
    let p1 = s.point3(&a.pos[1].0, a.pos[1].1)?;
    let c = solid::box_corners(p0, p1).map_err(|e| lang_diag(e, a.span, "not a box"))?;
    check_hex_range(&c, a.span)?;
    Ok(Value::HexShape(Rc::new(c)))
}

pub(super) fn hex_shape(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&[])?;
    a.arity_positional(
        8,
        "hex(p0, …, p7): bottom face counter-clockwise, then the top face",
    )?;
    let mut c = [DVec3::ZERO; 8];
    for (k, (v, sp)) in a.pos.iter().enumerate() {
        c[k] = s.point3(v, *sp)?;
    }
    check_hex_range(&c, a.span)?;
    solid::check_hex_corners(&c).map_err(|e| lang_diag(e, a.span, "inverted hex"))?;
    Ok(Value::HexShape(Rc::new(c)))
}
