//! Edge meshes: `uniform`, `graded`, `nodes`, `arc`, `line` — the shape of
//! one block edge (straight or a circular arc) and the distribution of its
//! nodes (uniform, geometric, explicit).

use super::*;

/// Every edge-mesh builtin: the shape from `arc`'s through-point, the
/// distribution from `ratio` or `nodes`.
pub(super) fn edge_mesh(s: &mut Session, a: &Args) -> R<Value> {
    let mut em = EdgeMesh::default();
    let allowed: &[&str] = match a.name {
        "arc" => &["through", "ratio", "nodes"],
        "line" => &["ratio", "nodes"],
        "graded" => &["ratio"],
        _ => &[],
    };
    a.allow(allowed)?;
    let mut ratio = a.get("ratio");
    let mut list = a.get("nodes");
    match a.name {
        "uniform" => a.arity(0, "uniform()")?,
        "line" => a.arity(0, "line(ratio = 2) or line(nodes = [...])")?,
        "graded" => {
            if ratio.is_none() {
                a.arity(1, "graded(2.0)")?;
                ratio = Some(a.pos[0].clone());
            } else {
                a.arity(0, "graded(ratio = 2.0)")?;
            }
        }
        "nodes" => {
            a.arity(1, "nodes([0, 0.2, 0.5, 1])")?;
            list = Some(a.pos[0].clone());
        }
        _ => em.shape = arc_shape(s, a)?,
    }
    if let Some((v, sp)) = ratio {
        em.distribution = geometric(s, &v, sp)?;
    }
    if let Some((v, sp)) = list {
        em.distribution = explicit(s, &v, sp)?;
    }
    Ok(Value::EdgeMesh(em))
}

/// `arc((x, y))`, `arc(through = (x, y))`, or a 3D through-point.
fn arc_shape(s: &mut Session, a: &Args) -> R<Shape> {
    let (v, sp) = match a.get("through") {
        Some(t) => {
            a.arity(0, "arc(through = (x, y))")?;
            t
        }
        None => {
            a.arity(1, "arc((x, y))")?;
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
