//! Values of the language and their text forms (numbers, points, lists), and arithmetic.

use super::*;

#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    Str(String),
    Point(DVec2),
    List(Vec<Value>),
    EdgeMesh(EdgeMesh),
    /// Corners of a block shape, from `quad(...)` or `polygon(...)`.
    Shape(Vec<DVec2>),
    /// A defined block, by name.
    Block(String),
    /// Edge k of a block (`B[k]`).
    Edge(String, usize),
    /// A template's family of internal vectors (`variants B with …`).
    Variants(Rc<Family>),
    /// Blocks joined into one conformal mesh (`network(A, B, …)`), by name.
    Network(Rc<Vec<String>>),
    /// A blocking given vertex by vertex (`blocking(vertices = …, quads = …)`).
    UserBlocking(Rc<UserBlocking>),
    /// An expression in `x` and `y`, evaluated where it is used (`field(…)`).
    Field(Rc<Expr>),
    /// A 3D point `(x, y, z)`.
    Point3(glam::DVec3),
    /// Corners of a hex block shape, from `box(...)` or `hex(...)`.
    HexShape(Rc<[glam::DVec3; 8]>),
    /// A defined 3D block, by name (src/build/solid/).
    HexBlock(String),
    /// A built 3D result (`extrude(...)`).
    Solid(Rc<crate::build::solid::Solid>),
    /// A surface to project onto (`circle`, `sphere`, `surface("….stl")`, …).
    Surface(crate::surface::Surface),
    /// A block array (`block W[i] = …`) by name, or the part of it under
    /// the leading indices (`W[1]` of an array `W[i][j]`).
    Blocks(Name, Vec<usize>),
}

impl Value {
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Number(_) => "a number",
            Value::Str(_) => "a string",
            Value::Point(_) => "a point",
            Value::List(_) => "a list",
            Value::EdgeMesh(_) => "an edge mesh",
            Value::Shape(_) => "a block shape",
            Value::Block(_) => "a block",
            Value::Edge(..) => "a block edge",
            Value::Variants(_) => "a variant family",
            Value::Network(_) => "a network",
            Value::UserBlocking(_) => "a blocking",
            Value::Field(_) => "a field",
            Value::Point3(_) => "a 3D point",
            Value::Surface(_) => "a surface",
            Value::Blocks(..) => "a block array",
            Value::HexShape(_) => "a hex block shape",
            Value::HexBlock(_) => "a 3D block",
            Value::Solid(_) => "a 3D mesh",
        }
    }
}

pub(super) fn fmt_list(xs: &[u32]) -> String {
    let parts: Vec<String> = xs.iter().map(|x| x.to_string()).collect();
    format!("[{}]", parts.join(", "))
}

pub(super) fn fmt_fixed(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// Four significant digits, for small relative figures.
pub(super) fn fmt_sig(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e-3 {
        format!("{x:.4}")
    } else {
        format!("{x:.3e}")
    }
}

pub(super) fn fmt_non_finite(x: f64) -> &'static str {
    if x.is_nan() {
        "not a number (NaN)"
    } else if x > 0.0 {
        "infinite"
    } else {
        "−infinite"
    }
}

pub(super) fn shape_text(c: &[DVec2]) -> String {
    let pts: Vec<String> = c.iter().map(|&p| fmt_point(p)).collect();
    let f = if c.len() == 4 { "quad" } else { "polygon" };
    format!("{f}({})", pts.join(", "))
}

/// Numbers of a number, point or (nested) list, in order.
pub(super) fn flatten_numbers(v: &Value) -> Option<Vec<f64>> {
    match v {
        Value::Number(x) => Some(vec![*x]),
        Value::Point(p) => Some(vec![p.x, p.y]),
        Value::List(items) => {
            let mut out = vec![];
            for it in items {
                out.extend(flatten_numbers(it)?);
            }
            Some(out)
        }
        _ => None,
    }
}

pub(super) fn binary(op: BinOp, l: Value, r: Value, ls: Span, rs: Span, whole: Span) -> R<Value> {
    use Value::*;
    let sym = match op {
        BinOp::Add => "+",
        BinOp::Sub => "-",
        BinOp::Mul => "*",
        BinOp::Div => "/",
    };
    let res = match (op, &l, &r) {
        (BinOp::Add, Number(a), Number(b)) => Number(a + b),
        (BinOp::Sub, Number(a), Number(b)) => Number(a - b),
        (BinOp::Mul, Number(a), Number(b)) => Number(a * b),
        (BinOp::Div, Number(a), Number(b)) => {
            if *b == 0.0 {
                return Err(Diagnostic::error(codes::DOMAIN, "division by zero")
                    .label(rs, "this is 0")
                    .help("the divisor must not be zero")
                    .into());
            }
            Number(a / b)
        }
        (BinOp::Add, Point(a), Point(b)) => Point(*a + *b),
        (BinOp::Sub, Point(a), Point(b)) => Point(*a - *b),
        (BinOp::Mul, Number(a), Point(b)) => Point(*a * *b),
        (BinOp::Mul, Point(a), Number(b)) => Point(*a * *b),
        (BinOp::Div, Point(a), Number(b)) if *b != 0.0 => Point(*a / *b),
        (BinOp::Add, Point3(a), Point3(b)) => Point3(*a + *b),
        (BinOp::Sub, Point3(a), Point3(b)) => Point3(*a - *b),
        (BinOp::Mul, Number(a), Point3(b)) => Point3(*a * *b),
        (BinOp::Mul, Point3(a), Number(b)) => Point3(*a * *b),
        (BinOp::Div, Point3(a), Number(b)) if *b != 0.0 => Point3(*a / *b),
        _ => {
            return Err(Diagnostic::error(
                codes::TYPE,
                format!("cannot compute {} {sym} {}", l.type_name(), r.type_name()),
            )
            .label(ls, l.type_name())
            .label(rs, r.type_name())
            .label(whole, "")
            .help("arithmetic works on numbers, and on points with + - and scaling by a number")
            .into())
        }
    };
    Ok(res)
}
