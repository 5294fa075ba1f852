//! Several blocks as one mesh: `network`, `blocking` (vertex by vertex),
//! `field` (a size that varies in space) and `extrude` (2D into hexes).

use super::*;
use crate::build::solid;

/// `blocking(vertices = [...], quads = [...], dims = [...], fixed = [...])`.
pub(super) fn blocking(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&["vertices", "quads", "dims", "fixed"])?;
    a.arity(0, "blocking(vertices = [...], quads = [...], dims = [...])")?;
    let need = |k: &str| -> R<(Value, Span)> {
        a.get(k).ok_or_else(|| {
            Fail::from(
                Diagnostic::error(codes::ARGUMENT, format!("`blocking` needs `{k} = [...]`"))
                    .label(a.span, format!("no {k}"))
                    .help("write blocking(vertices = [(0, 0), …], quads = [[0, 1, 4, 3], …], dims = [4, 4])"),
            )
        })
    };
    let (vs, vspan) = need("vertices")?;
    let (qs, qspan) = need("quads")?;
    let Value::List(vs) = vs else {
        return Err(type_error("a list of points", &vs, vspan, ""));
    };
    let mut vertices = vec![];
    for v in &vs {
        vertices.push(s.point(v, vspan)?);
    }
    let Value::List(qs) = qs else {
        return Err(type_error(
            "a list of quads like [[0, 1, 4, 3]]",
            &qs,
            qspan,
            "",
        ));
    };
    let mut quads = vec![];
    for q in &qs {
        let c = vertex_indices(s, q, qspan)?;
        if c.len() != 4 {
            return Err(Diagnostic::error(
                codes::ARITY,
                format!("a sub-block has 4 corners, found {}", c.len()),
            )
            .label(qspan, "expected [v0, v1, v2, v3]")
            .help("list each sub-block's vertex indices counter-clockwise")
            .into());
        }
        quads.push([c[0], c[1], c[2], c[3]]);
    }
    let dims = sub_block_dims(a.get("dims"), quads.len())?;
    let fixed = match a.get("fixed") {
        None => None,
        Some((v, _)) => Some(vertex_indices(s, &v, qspan)?),
    };
    let u = UserBlocking {
        vertices,
        quads,
        dims,
        fixed,
    };
    user_build(&u, a.span, true)?;
    Ok(Value::UserBlocking(Rc::new(u)))
}

fn vertex_indices(s: &Session, v: &Value, span: Span) -> R<Vec<usize>> {
    match v {
        Value::List(items) => items.iter().map(|x| s.index_number(x, span)).collect(),
        other => Err(type_error("a list of vertex indices", other, span, "")),
    }
}

/// `dims`: one number for all, [a, b] for all, or one [a, b] per quad.
fn sub_block_dims(dims: Option<(Value, Span)>, quads: usize) -> R<Vec<[u32; 2]>> {
    let what = "division number";
    Ok(match dims {
        None => vec![[4, 4]; quads],
        Some((Value::Number(x), s)) => {
            let n = division_number(&Value::Number(x), s, what)?;
            vec![[n, n]; quads]
        }
        Some((Value::List(items), s)) => {
            if items.len() == 2 && items.iter().all(|x| matches!(x, Value::Number(_))) {
                let a = division_number(&items[0], s, what)?;
                let b = division_number(&items[1], s, what)?;
                vec![[a, b]; quads]
            } else if items.len() == quads {
                let mut out = vec![];
                for it in &items {
                    match it {
                        Value::List(ab) if ab.len() == 2 => out.push([
                            division_number(&ab[0], s, what)?,
                            division_number(&ab[1], s, what)?,
                        ]),
                        other => {
                            return Err(type_error("[a, b] divisions of a sub-block", other, s, ""))
                        }
                    }
                }
                out
            } else {
                return Err(Diagnostic::error(
                    codes::ARITY,
                    format!(
                        "dims has {} entries but there are {quads} sub-blocks",
                        items.len(),
                    ),
                )
                .label(s, "wrong count")
                .help("give one [a, b] per sub-block, or one [a, b] for all")
                .into());
            }
        }
        Some((other, s)) => return Err(type_error("division numbers", &other, s, "")),
    })
}

/// `network(A, B, …, size = h, transitions = r)`: the blocks are checked
/// and the network built (without a mesh) now, so errors point at the call.
pub(super) fn network(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&["size", "transitions", "apart", "fill"])?;
    let mut names: Vec<String> = Vec::new();
    for (v, sp) in &a.pos {
        match v {
            Value::List(items) => {
                for it in items {
                    add_block(it, *sp, &mut names)?;
                }
            }
            _ => add_block(v, *sp, &mut names)?,
        }
    }
    if names.is_empty() {
        return Err(
            Diagnostic::error(codes::ARITY, "a network needs at least one block")
                .label(a.span, "no blocks")
                .help("write network(A, B, C)")
                .into(),
        );
    }
    if a.pos.iter().any(|(v, _)| holds_hex_block(v)) {
        return hex_network(s, a, &names);
    }
    if let Some((k, (_, sp, _))) = a.named.iter().find(|(k, _)| *k == "apart" || *k == "fill") {
        return Err(Diagnostic::error(
            codes::ARGUMENT,
            format!("`{k}` is for networks of 3D blocks"),
        )
        .label(*sp, "in a 2D network")
        .help("2D blocks of a network must meet edge to edge")
        .into());
    }
    let key = names.join(",");
    if let Some((v, sp, _)) = a.named.get("size") {
        match v {
            Value::Number(x) if *x > 0.0 => {}
            Value::Field(_) => {}
            other => {
                return Err(type_error(
                    "a positive element size or a field(…) of x and y",
                    other,
                    *sp,
                    "",
                ));
            }
        }
        s.network_sizes.insert(key.clone(), (v.clone(), *sp));
    } else {
        s.network_sizes.remove(&key);
    }
    match a.named.get("transitions") {
        Some((Value::Number(r), sp, _)) => {
            if r.is_nan() || *r <= 1.0 {
                return Err(Diagnostic::error(codes::ARGUMENT, "transitions must be a size ratio above 1")
                    .label(*sp, "not a ratio above 1")
                    .help("transitions = 1.5 inserts a transition where opposite edges want counts differing by more than 1.5×")
                    .into());
            }
            if !a.named.contains_key("size") {
                return Err(Diagnostic::error(
                    codes::ARGUMENT,
                    "automatic transitions need a size",
                )
                .label(*sp, "no size field")
                .help("write network(..., size = field(...), transitions = 1.5)")
                .into());
            }
            s.network_transitions.insert(key, *r);
        }
        Some((other, sp, _)) => return Err(type_error("a size ratio like 1.5", other, *sp, "")),
        None => {
            s.network_transitions.remove(&key);
        }
    }
    // build it now (no mesh), so errors point at this call
    s.network(&names, a.span, true)?;
    Ok(Value::Network(Rc::new(names)))
}

/// `network(H1, H2, …, size = h)` of 3D blocks: every block must be 3D.
fn hex_network(s: &mut Session, a: &Args, names: &[String]) -> R<Value> {
    for (v, sp) in &a.pos {
        let items = match v {
            Value::List(items) => items.as_slice(),
            one => std::slice::from_ref(one),
        };
        if let Some(two_d) = items.iter().find(|v| !matches!(v, Value::HexBlock(_))) {
            return Err(Diagnostic::error(
                codes::NETWORK,
                "a network joins either 2D blocks or 3D blocks, not both",
            )
            .label(*sp, format!("{} among 3D blocks", two_d.type_name()))
            .help("extrude the 2D part first (extrude(network(…), layers = n)) and join 3D blocks only")
            .into());
        }
    }
    if let Some((_, sp, _)) = a.named.get("transitions") {
        return Err(Diagnostic::error(
            codes::ARGUMENT,
            "automatic transitions are not available in 3D networks",
        )
        .label(*sp, "not in 3D")
        .help("refine the block that needs it with pair3d(…)")
        .into());
    }
    let size = match a.named.get("size") {
        None => None,
        Some((Value::Number(x), _, _)) if *x > 0.0 && x.is_finite() => Some(Value::Number(*x)),
        Some((Value::Field(f), _, _)) => Some(Value::Field(f.clone())),
        Some((other, sp, _)) => {
            return Err(type_error(
                "a positive element size or a field(…) of x, y and z",
                other,
                *sp,
                "",
            ))
        }
    };
    let apart = match a.named.get("apart") {
        None => false,
        Some((Value::Number(x), _, _)) if *x == 1.0 || *x == 0.0 => *x == 1.0,
        Some((other, sp, _)) => return Err(type_error("true or false", other, *sp, "")),
    };
    use crate::mesh::blockmesh_fill::HexFill;
    let fill = match a.named.get("fill") {
        None => HexFill::Transfinite,
        Some((Value::Str(w), _, _)) if w == "transfinite" => HexFill::Transfinite,
        Some((Value::Str(w), _, _)) if w == "blockmesh" => HexFill::BlockMesh,
        Some((other, sp, _)) => {
            return Err(type_error(
                "\"transfinite\" or \"blockmesh\"",
                other,
                *sp,
                "",
            ))
        }
    };
    let net = s.hex_network(names, size, apart, fill, a.span)?;
    Ok(Value::Solid(net))
}

fn holds_hex_block(v: &Value) -> bool {
    match v {
        Value::HexBlock(_) => true,
        Value::List(items) => items.iter().any(holds_hex_block),
        _ => false,
    }
}

fn add_block(v: &Value, sp: Span, names: &mut Vec<String>) -> R<()> {
    match v {
        Value::Block(b) | Value::HexBlock(b) => {
            if names.contains(b) {
                return Err(Diagnostic::error(
                    codes::NETWORK,
                    format!("block {b} is listed twice"),
                )
                .label(sp, "again")
                .help("list every block of the network once")
                .into());
            }
            names.push(b.clone());
            Ok(())
        }
        other => Err(type_error("a block", other, sp, "")),
    }
}

/// `field(expr)`: kept unevaluated; x and y are bound where it is used.
pub(super) fn field(s: &mut Session, call: &Call) -> R<Value> {
    match call.args.as_slice() {
        [a] if a.name.is_none() => {
            // evaluate once (x = y = z = 0) to report unknown names and
            // type errors here; whether the size is positive is checked
            // where the field is used, on the blocks' edges
            s.check_field(&a.value)?;
            Ok(Value::Field(Rc::new(a.value.clone())))
        }
        _ => Err(
            Diagnostic::error(codes::ARITY, "`field` takes one expression in x and y")
                .label(call.span, "expected field(expression)")
                .help("write e.g. field(0.02 + 0.1 * y)")
                .into(),
        ),
    }
}

/// `extrude(B, layers = n, height = h, ratio = r, back = "…", front = "…")`
/// of a 2D block or network.
pub(super) fn extrude(s: &mut Session, a: &Args) -> R<Value> {
    a.allow(&["layers", "height", "ratio", "back", "front"])?;
    a.arity_positional(1, "extrude(B, layers = 4, height = 1.0, ratio = 1.0)")?;
    let (source, source_span) = (&a.pos[0].0, a.pos[0].1);
    if !matches!(source, Value::Block(_) | Value::Network(_)) {
        return Err(type_error("a 2D block or network", source, source_span, ""));
    }
    let number = |k: &str, default: f64| -> R<f64> {
        match a.named.get(k) {
            Some((Value::Number(x), _, _)) => Ok(*x),
            Some((v, sp, _)) => Err(type_error("a number", v, *sp, "")),
            None => Ok(default),
        }
    };
    let layers = number("layers", 1.0)?;
    let height = number("height", 1.0)?;
    let ratio = number("ratio", 1.0)?;
    // cap names: `back` at z = 0, `front` at the top
    let cap = |k: &str, default: &str| -> R<String> {
        match a.named.get(k) {
            Some((Value::Str(x), sp, _)) => {
                check_patch_name(x, *sp)?;
                Ok(x.clone())
            }
            Some((v, sp, _)) => Err(type_error("a name in quotes", v, *sp, "")),
            None => Ok(default.to_string()),
        }
    };
    let caps = [cap("back", "back")?, cap("front", "front")?];
    if !(1.0..=1e7).contains(&layers) || layers.fract() != 0.0 {
        let sp = a.named.get("layers").map(|x| x.1).unwrap_or(a.span);
        return Err(Diagnostic::error(
            codes::ARGUMENT,
            format!(
                "layers must be a whole number from 1 to 10^7, found {}",
                fmt_num(layers)
            ),
        )
        .label(sp, "not a layer count")
        .help("e.g. layers = 4")
        .into());
    }
    // the 2D blocking alone first: the cap before any mesh
    let (of, cells) = s.extruded_source(source, source_span)?;
    solid::extrusion_cap(cells, layers as u32)
        .map_err(|e| lang_diag(e, a.span, "cannot extrude"))?;
    let extrusion = solid::Extrusion {
        of,
        layers: layers as u32,
        height,
        ratio,
        caps,
    };
    s.sweep(source, source_span, extrusion, a.span)
}
