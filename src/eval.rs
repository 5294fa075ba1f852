//! The evaluator: AST → values, blocks and effects (print, write). It
//! collects every diagnostic it can: a failing statement poisons the names
//! it binds, so later statements that use them stay quiet instead of
//! cascading.

#[path = "hex/eval3.rs"]
mod eval3;

use crate::build::{self, BlockSpec, BuildError, Built, Family, Internal, Objective, Refinement};
use crate::diag::{did_you_mean, Diagnostic, Span};
use crate::divisions::{self, Bounds};
use crate::edge_mesh::{Distribution, EdgeMesh, Shape};
use crate::network;
use crate::syntax::{self, BinOp, Call, CmpOp, Expr, ExprKind, Stmt, StmtKind};
use crate::template::{self, Orientation, TemplateDef};
use crate::user_blocking::{self, UserBlocking, UserBlockingError};
use crate::write;
use glam::DVec2;
use imbl::OrdMap;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::rc::Rc;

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
    Shape3(Rc<[glam::DVec3; 8]>),
    /// A defined 3D block, by name (src/hex/lang.rs).
    Block3(String),
    /// A built 3D result (`extrude(...)`).
    Solid(Rc<crate::hex::lang::Solid>),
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
            Value::Shape3(_) => "a hex block shape",
            Value::Block3(_) => "a 3D block",
            Value::Solid(_) => "a 3D mesh",
        }
    }
}

/// Formats a number: integers without a fraction, others to 9 decimals.
pub fn fmt_num(x: f64) -> String {
    if x.is_finite() && x.fract() == 0.0 && x.abs() < 1e15 {
        return format!("{}", x as i64);
    }
    // very small or very large: scientific, so that 1e-320 is not "0"
    if x.is_finite() && x != 0.0 && (x.abs() < 1e-6 || x.abs() >= 1e15) {
        // the shortest form that reads back as x (a subnormal 1e-320 is
        // 9.99988867e-321 to nine digits)
        let short = format!("{x:e}");
        if short.len() <= 16 {
            return short;
        }
        let s = format!("{x:.8e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        return format!("{mantissa}e{exponent}");
    }
    let s = format!("{x:.9}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

pub fn fmt_point(p: DVec2) -> String {
    format!("({}, {})", fmt_num(p.x), fmt_num(p.y))
}

fn fmt_list(xs: &[u32]) -> String {
    let parts: Vec<String> = xs.iter().map(|x| x.to_string()).collect();
    format!("[{}]", parts.join(", "))
}

/// A block in the session: its description, where it was defined, and the
/// last build (cleared whenever the description changes).
#[derive(Debug, Clone)]
pub struct BlockState {
    pub spec: BlockSpec,
    pub def_span: Span,
    pub divisions_span: Option<Span>,
    pub refine_span: Option<Span>,
    pub built: Option<Rc<Built>>,
    /// The last `variants` family of this block.
    pub variants: Option<Rc<Family>>,
    /// `edge B[k] count n / >= n / <= n`, with their spans.
    pub edge_limits: Vec<EdgeLimits>,
    /// Where each edge was named (`edge B[k] named "…"`).
    pub name_spans: Vec<Option<Span>>,
}

/// What an edge statement asked of one edge's division number.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EdgeLimits {
    pub count: Option<(u32, Span)>,
    pub min: Option<(u32, Span)>,
    pub max: Option<(u32, Span)>,
}

impl EdgeLimits {
    fn plain(&self) -> network::EdgeLimit {
        network::EdgeLimit {
            count: self.count.map(|c| c.0 as f64),
            min: self.min.map(|c| c.0),
            max: self.max.map(|c| c.0),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Binding {
    Value(Value),
    /// The statement that bound it failed; uses stay silent.
    Poisoned,
}

/// Error of an expression: diagnostics, or a use of a poisoned name
/// (already reported).
#[derive(Debug)]
enum Fail {
    Diags(Vec<Diagnostic>),
    Poisoned,
}

impl From<Diagnostic> for Fail {
    fn from(d: Diagnostic) -> Fail {
        Fail::Diags(vec![d])
    }
}

type R<T> = Result<T, Fail>;

/// A block's build, or the diagnostics of why it cannot be built.
pub type BlockBuild = Result<Rc<Built>, Vec<Diagnostic>>;

#[derive(Debug, Clone)]
pub struct Options {
    pub out_dir: PathBuf,
    pub allow_outside_out: bool,
    /// `blk check`: no mesh, no files, no printing.
    pub check_only: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            out_dir: PathBuf::from("."),
            allow_outside_out: false,
            check_only: false,
        }
    }
}

/// A bound name: shared text, so that copying a map node (a persistent
/// map copies the nodes on the path of an insert) copies no strings.
pub type Name = Rc<str>;

/// A map key from any string (`&String` coerces).
fn name_key(s: &str) -> &str {
    s
}

/// The session's state lives in persistent maps (`imbl`): cloning a session
/// — the REPL does before every input, to restore it on error — shares
/// the unchanged entries instead of copying them, so a long session stays
/// linear.
#[derive(Debug, Clone)]
pub struct Session {
    bindings: OrdMap<Name, Binding>,
    pub blocks: OrdMap<Name, BlockState>,
    /// 3D blocks (`box`, `hex`, `extrude`), see src/hex/lang.rs.
    pub blocks3: OrdMap<Name, crate::hex::lang::Block3>,
    /// Block names in definition order.
    pub block_order: imbl::Vector<String>,
    pub options: Options,
    output: String,
    /// Files written so far (relative to the output directory).
    pub written: imbl::Vector<PathBuf>,
    /// Element size of a network (by its block list): a number or a field.
    network_sizes: OrdMap<String, (Value, Span)>,
    /// Automatic transitions of a network: the size ratio that triggers one.
    network_transitions: OrdMap<String, f64>,
    /// Last build of each network, with the block descriptions it came from.
    network_cache: OrdMap<String, (Vec<BlockSpec>, Rc<network::Network>)>,
    /// Patch types given to boundary names, and the default patch.
    pub boundary: crate::boundary::BoundaryNames,
    /// Where each name's type was given (for conflicts).
    patch_type_spans: OrdMap<String, Span>,
}

pub const KEYWORDS: &[&str] = &[
    "let",
    "block",
    "edge",
    "refine",
    "with",
    "constrain",
    "print",
    "write",
    "divisions",
    "exact",
    "named",
    "count",
    "type",
    "face",
    "boundary",
    "default",
    "variants",
    "ascii",
    "binary",
];

pub const BUILTINS: &[&str] = &[
    "quad", "polygon", "uniform", "graded", "nodes", "arc", "line", "sqrt", "sin", "cos", "tan",
    "atan2", "abs", "min", "max", "round", "floor", "ceil", "len", "network", "blocking", "field",
    "box", "hex", "extrude",
];

impl Session {
    pub fn new(options: Options) -> Session {
        let mut s = Session {
            bindings: OrdMap::new(),
            blocks: OrdMap::new(),
            blocks3: OrdMap::new(),
            block_order: imbl::Vector::new(),
            options,
            output: String::new(),
            written: imbl::Vector::new(),
            network_sizes: OrdMap::new(),
            network_transitions: OrdMap::new(),
            network_cache: OrdMap::new(),
            boundary: Default::default(),
            patch_type_spans: OrdMap::new(),
        };
        s.bindings.insert(
            "pi".into(),
            Binding::Value(Value::Number(std::f64::consts::PI)),
        );
        s
    }

    pub fn take_output(&mut self) -> String {
        std::mem::take(&mut self.output)
    }

    /// The built block (with its mesh), building it if needed.
    pub fn built(&mut self, name: &str) -> BlockBuild {
        match self.ensure_built(name, false) {
            Ok(b) => Ok(b),
            Err(Fail::Diags(d)) => Err(d),
            Err(Fail::Poisoned) => Err(vec![]),
        }
    }

    /// Every defined block in definition order, built with its mesh (the
    /// cached build is reused); a block that cannot be built gives its
    /// diagnostics instead. Used by `blk test` snapshots.
    pub fn built_blocks(&mut self) -> Vec<(String, BlockBuild)> {
        let names = self.block_order.clone();
        names
            .into_iter()
            .map(|n| {
                let r = self.built(&n);
                (n, r)
            })
            .collect()
    }

    /// The number bound to `name`, if it is one (for tests and embedders).
    pub fn bound_number(&self, name: &str) -> Option<f64> {
        match self.bindings.get(name_key(name)) {
            Some(Binding::Value(Value::Number(x))) => Some(*x),
            _ => None,
        }
    }

    /// Names bound in the session (for completion).
    pub fn names(&self) -> Vec<String> {
        self.bindings.keys().map(|k| k.to_string()).collect()
    }

    /// Parses and runs a whole source; returns all diagnostics.
    pub fn run_source(&mut self, source: &str) -> Vec<Diagnostic> {
        self.run_source_at(source, 0)
    }

    /// As [`Session::run_source`] for a source at byte `base` of the
    /// session's text (see [`syntax::parse_program_at`]).
    pub fn run_source_at(&mut self, source: &str, base: usize) -> Vec<Diagnostic> {
        let (program, mut diags) = syntax::parse_program_at(source, base);
        let mut failed = program.failed.iter().peekable();
        for stmt in &program.stmts {
            // a statement that failed to parse poisons the name it targets
            while let Some((pos, name)) = failed.peek() {
                if *pos > stmt.span.start {
                    break;
                }
                self.poison(name);
                failed.next();
            }
            diags.extend(self.run_stmt(stmt, false));
        }
        diags.sort_by_key(|d| d.primary_span().map(|s| s.start).unwrap_or(0));
        // one cause, one diagnostic: a failure met again by a later use (a
        // refinement that cannot be placed, read by `print` and `write`) is
        // the same diagnostic, shown once
        let mut seen = std::collections::HashSet::new();
        diags.retain(|d| {
            let spans: Vec<(usize, usize)> = d
                .labels
                .iter()
                .map(|l| (l.span.start, l.span.end))
                .collect();
            seen.insert((d.code, d.message.clone(), spans))
        });
        diags
    }

    /// Runs one statement. `echo`: print the value of bindings and bare
    /// expressions (the REPL).
    pub fn run_stmt(&mut self, stmt: &Stmt, echo: bool) -> Vec<Diagnostic> {
        match self.stmt(stmt, echo) {
            Ok(()) => vec![],
            Err(Fail::Poisoned) => vec![],
            Err(Fail::Diags(d)) => d,
        }
    }

    fn poison(&mut self, name: &str) {
        self.bindings
            .insert(name.to_string().into(), Binding::Poisoned);
        self.blocks.remove(name_key(name));
        self.block_order.retain(|b| b != name);
    }

    fn emit(&mut self, text: &str) {
        if !self.options.check_only {
            self.output.push_str(text);
            if !text.ends_with('\n') {
                self.output.push('\n');
            }
        }
    }

    fn stmt(&mut self, stmt: &Stmt, echo: bool) -> R<()> {
        match &stmt.kind {
            StmtKind::Let { name, value } => {
                let v = self.expr(value);
                match v {
                    Ok(v) => {
                        if echo {
                            let shown = self.show(&v)?;
                            self.emit(&format!("{} = {}", name.name, shown));
                        }
                        self.bindings
                            .insert(name.name.clone().into(), Binding::Value(v));
                        Ok(())
                    }
                    Err(e) => {
                        self.bindings
                            .insert(name.name.clone().into(), Binding::Poisoned);
                        Err(e)
                    }
                }
            }
            StmtKind::Block {
                name,
                value,
                divisions,
            } => {
                let r =
                    self.define_block(&name.name, name.span, value, divisions.as_ref(), stmt.span);
                match r {
                    Ok(()) => {
                        if echo {
                            let text = self.echo_block(&name.name);
                            self.emit(&text);
                        }
                        Ok(())
                    }
                    Err(e) => {
                        self.bindings
                            .insert(name.name.clone().into(), Binding::Poisoned);
                        self.blocks.remove(name_key(&name.name));
                        self.block_order.retain(|b| b != &name.name);
                        Err(e)
                    }
                }
            }
            StmtKind::Face {
                target,
                label,
                patch_type,
            } => {
                let (block, k) = match self.expr(target)? {
                    Value::Edge(b, k) if self.blocks3.contains_key(name_key(&b)) => (b, k),
                    other => {
                        return Err(Diagnostic::error(
                            "blk::type",
                            format!(
                                "`face` needs a face of a 3D block like H[0], found {}",
                                other.type_name()
                            ),
                        )
                        .label(target.span, "not a 3D block face")
                        .help("2D blocks name their edges: edge B[k] named \"wall\"; box/hex blocks their faces 0..5")
                        .into())
                    }
                };
                // everything is checked before anything changes
                let kind = match patch_type {
                    Some(t) => Some(self.checked_patch_type(&label.value, t)?),
                    None => None,
                };
                self.face3(&block, k, target.span, label)?;
                if let (Some(t), Some(kind)) = (patch_type, kind) {
                    self.record_patch_type(&label.value, kind, t.span);
                }
                Ok(())
            }
            StmtKind::Boundary {
                default,
                name,
                patch_type,
            } => {
                check_patch_name(&name.value, name.span)?;
                if *default {
                    // the default is a name like any other: one type, no cyclic
                    let kind = match patch_type {
                        Some(t) => {
                            let kind = self.checked_patch_type_as(&name.value, t, true)?;
                            if matches!(kind, crate::boundary::PatchKind::Cyclic { .. }) {
                                return Err(Diagnostic::error(
                                    "blk::patch-type",
                                    "the default patch cannot be cyclic",
                                )
                                .label(t.span, "cyclic default")
                                .help("the default patch takes every unnamed face; name the periodic edges or faces and give them type cyclic(\"partner\")")
                                .into());
                            }
                            self.record_patch_type(&name.value, kind.clone(), t.span);
                            kind
                        }
                        None => match self.boundary.kinds.get(&name.value) {
                            Some(crate::boundary::PatchKind::Cyclic { .. }) => {
                                return Err(Diagnostic::error(
                                    "blk::patch-type",
                                    format!(
                                        "{:?} is cyclic and cannot be the default patch",
                                        name.value
                                    ),
                                )
                                .label(name.span, "a cyclic name")
                                .help("choose another name for the unnamed boundary")
                                .into())
                            }
                            Some(k) => k.clone(),
                            None => self.boundary.default.kind.clone(),
                        },
                    };
                    self.boundary.default = crate::boundary::Patch {
                        name: name.value.clone(),
                        kind,
                    };
                    return Ok(());
                }
                match patch_type {
                    Some(t) => self.set_patch_type(&name.value, t),
                    None => Err(Diagnostic::error(
                        "blk::patch-type",
                        format!("`boundary \"{}\"` needs a type", name.value),
                    )
                    .label(name.span, "no type given")
                    .help(format!("e.g. boundary \"{}\" type empty", name.value))
                    .into()),
                }
            }
            StmtKind::Edge {
                target,
                value,
                label,
                patch_type,
                limits,
            } => {
                let (block, k) = match self.expr(target)? {
                    Value::Edge(b, k) => (b, k),
                    other => return Err(Diagnostic::error(
                        "blk::type",
                        format!(
                            "`edge` needs a block edge like B[0], found {}",
                            other.type_name()
                        ),
                    )
                    .label(target.span, "not a block edge")
                    .help("block edges are numbered 0..3: edge k runs from corner k to corner k+1")
                    .into()),
                };
                let mesh = match value {
                    Some(v) => Some(self.edge_mesh_value(v)?),
                    None => None,
                };
                if self.blocks3.contains_key(name_key(&block)) {
                    return self.edge3(
                        &block,
                        k,
                        mesh,
                        value.as_ref().map(|v| v.span),
                        label.as_ref(),
                    );
                }
                if let Some(m) = &mesh {
                    if matches!(m.shape, Shape::Arc3 { .. }) {
                        return Err(Diagnostic::error(
                            "blk::edge",
                            "a 2D block edge needs a 2D arc through-point",
                        )
                        .label(value.as_ref().map(|v| v.span).unwrap_or_default(), "3D point on a 2D block")
                        .help("write arc((x, y)) on 2D blocks; arc((x, y, z)) is for box(...)/hex(...) blocks")
                        .into());
                    }
                }
                // `count n`, `>= n`, `<= n`: whole numbers >= 1
                let mut parsed = Vec::with_capacity(limits.len());
                for l in limits {
                    let v = self.expr(&l.value)?;
                    let n = division_number(&v, l.value.span, "edge division number")?;
                    if n == 0 {
                        return Err(Diagnostic::error(
                            "blk::division",
                            "an edge needs at least one division",
                        )
                        .label(l.value.span, "0 here")
                        .help("give a count or bound of at least 1")
                        .into());
                    }
                    parsed.push((l.kind, n, l.span));
                }
                if let Some(l) = label {
                    check_patch_name(&l.value, l.span)?;
                    if let Some(t) = patch_type {
                        self.set_patch_type(&l.value, t)?;
                    }
                }
                let st = self
                    .blocks
                    .get_mut(name_key(&block))
                    .ok_or(Fail::Poisoned)?;
                for (kind, n, sp) in parsed {
                    let lim = &mut st.edge_limits[k];
                    match kind {
                        syntax::LimitKind::Count => lim.count = Some((n, sp)),
                        syntax::LimitKind::AtLeast => lim.min = Some((n, sp)),
                        syntax::LimitKind::AtMost => lim.max = Some((n, sp)),
                    }
                }
                if let Some(m) = mesh {
                    st.spec.edges[k] = m;
                }
                if let Some(l) = label {
                    check_patch_name(&l.value, l.span)?;
                    st.spec.edge_names[k] = l.value.clone();
                    st.spec.edge_named[k] = true;
                    if let Some(s) = st.name_spans.get_mut(k) {
                        *s = Some(l.span);
                    }
                }
                st.built = None;
                Ok(())
            }
            StmtKind::Refine {
                block,
                template,
                exact,
            } => {
                // a block whose refinement failed is silenced afterwards:
                // its later uses would only repeat the cause (or report a
                // consequence, like the divisions the template was to give)
                if let Err(e) = self.refine(block, template, stmt.span, *exact) {
                    if !matches!(e, Fail::Poisoned) {
                        self.poison(&block.name);
                        self.blocks3.remove(name_key(&block.name));
                    }
                    return Err(e);
                }
                if echo {
                    let text = if self.blocks3.contains_key(name_key(&block.name)) {
                        self.echo3(&block.name)
                    } else {
                        self.describe_block(&block.name)?
                    };
                    self.emit(&text);
                }
                Ok(())
            }
            StmtKind::Variants { block, template } => self.variants(block, template),
            StmtKind::Constrain {
                lhs,
                op,
                op_span,
                rhs,
            } => {
                let l = self.expr(lhs);
                let r = self.expr(rhs);
                let (l, r) = match (l, r) {
                    (Ok(l), Ok(r)) => (l, r),
                    (Err(Fail::Diags(mut a)), Err(Fail::Diags(b))) => {
                        a.extend(b);
                        return Err(Fail::Diags(a));
                    }
                    (Err(e), _) | (_, Err(e)) => return Err(e),
                };
                // lists and points compare element-wise with == and !=
                if !matches!(l, Value::Number(_)) && matches!(op, CmpOp::Eq | CmpOp::Ne) {
                    let (a, b) = (flatten_numbers(&l), flatten_numbers(&r));
                    if let (Some(a), Some(b)) = (a, b) {
                        let equal = a.len() == b.len()
                            && a.iter()
                                .zip(&b)
                                .all(|(x, y)| (x - y).abs() <= 1e-9 * (1.0 + x.abs().max(y.abs())));
                        if equal == (*op == CmpOp::Eq) {
                            return Ok(());
                        }
                        let ls = self.show(&l)?;
                        let rs = self.show(&r)?;
                        return Err(Diagnostic::error(
                            "blk::constraint",
                            format!("constraint violated: {ls} {} {rs} is false", op.symbol()),
                        )
                        .label(lhs.span, format!("this is {ls}"))
                        .label(rhs.span, format!("this is {rs}"))
                        .help(if equal {
                            "both sides are equal".to_string()
                        } else {
                            "the two sides differ".to_string()
                        })
                        .into());
                    }
                }
                let lv = self.number(&l, lhs.span)?;
                let rv = self.number(&r, rhs.span)?;
                let eps = 1e-9 * (1.0 + lv.abs().max(rv.abs()));
                let holds = match op {
                    CmpOp::Eq => (lv - rv).abs() <= eps,
                    CmpOp::Ne => (lv - rv).abs() > eps,
                    CmpOp::Le => lv <= rv + eps,
                    CmpOp::Ge => lv + eps >= rv,
                    CmpOp::Lt => lv < rv - eps,
                    CmpOp::Gt => lv > rv + eps,
                };
                if holds {
                    return Ok(());
                }
                Err(Diagnostic::error(
                    "blk::constraint",
                    format!(
                        "constraint violated: {} {} {} is false",
                        fmt_num(lv),
                        op.symbol(),
                        fmt_num(rv)
                    ),
                )
                .label(lhs.span, format!("this is {}", fmt_num(lv)))
                .label(rhs.span, format!("this is {}", fmt_num(rv)))
                .label(*op_span, "")
                .help(constraint_help(*op, lv, rv))
                .into())
            }
            StmtKind::Print { value } => {
                let v = self.expr(value)?;
                let text = match &v {
                    Value::Block(name) => self.describe_block(name)?,
                    Value::Network(names) => self.describe_network(names, value.span)?,
                    Value::UserBlocking(u) => self.describe_user_blocking(u, value.span)?,
                    Value::Block3(_) | Value::Solid(_) => {
                        let s = self.solid(&v, value.span)?;
                        crate::hex::lang::describe(&s)
                    }
                    _ => self.show(&v)?,
                };
                self.emit(&text);
                Ok(())
            }
            StmtKind::Write { value, path, mode } => {
                let v = self.expr(value)?;
                if let Value::Variants(f) = &v {
                    return self.write_family(f, path);
                }
                if let Value::Network(names) = &v {
                    return self.write_network(names, value.span, path, mode.as_ref());
                }
                if let Value::UserBlocking(u) = &v {
                    let u = u.clone();
                    let (format, encoding, target) = self.write_target(path, mode.as_ref())?;
                    let placed = user_build(&u, value.span, self.options.check_only)?;
                    if self.options.check_only {
                        return Ok(());
                    }
                    return self.write_merged(
                        "blocking",
                        &placed.blocking,
                        &placed.positions,
                        placed.mesh,
                        placed.quality,
                        placed.min_block_angle,
                        (format, encoding, target),
                        path,
                    );
                }
                if let Value::Block3(_) | Value::Solid(_) = &v {
                    return self.write3(&v, value.span, path, mode.as_ref());
                }
                let Value::Block(name) = v else {
                    return Err(Diagnostic::error(
                        "blk::type",
                        format!("`write` needs a block, found {}", v.type_name()),
                    )
                    .label(value.span, "not a block")
                    .help("write a block defined with `block B = quad(...)`")
                    .into());
                };
                self.write_block(&name, value.span, path, mode.as_ref())
            }
            StmtKind::Expr(e) => {
                if !echo {
                    // in a script a value on its own does nothing: most likely
                    // a typo such as `let x = 3 3`
                    return Err(Diagnostic::error("blk::bare-expression", "a value on its own does nothing in a script")
                        .label(e.span, "this value is not used")
                        .help("write `print …` to show it, or join it to the previous line with an operator")
                        .into());
                }
                let v = self.expr(e)?;
                if echo {
                    let text = match &v {
                        Value::Block(name) => self.describe_block(name)?,
                        Value::Block3(name) => self.echo3(name),
                        _ => self.show(&v)?,
                    };
                    self.emit(&text);
                }
                Ok(())
            }
        }
    }

    fn lookup(&self, name: &str, span: Span) -> R<Value> {
        match self.bindings.get(name_key(name)) {
            Some(Binding::Value(v)) => Ok(v.clone()),
            Some(Binding::Poisoned) => Err(Fail::Poisoned),
            None => {
                let cands: Vec<&str> = self.bindings.keys().map(|s| &**s).collect();
                let mut d =
                    Diagnostic::error("blk::unknown-name", format!("unknown name `{name}`"))
                        .label(span, "not defined");
                d = match did_you_mean(name, cands.iter().copied().chain(BUILTINS.iter().copied()))
                {
                    Some(s) => d.help(format!("did you mean `{s}`?")),
                    None => d.help("define it first, e.g. `let x = 1` or `block B = quad(...)`"),
                };
                Err(d.into())
            }
        }
    }

    /// Evaluates `e`; a number that is not finite (1e309, 0 * 1e309, 1 / 0,
    /// sqrt(-1)) is a diagnostic at the expression that made it, so none
    /// reaches geometry or a file.
    fn expr(&mut self, e: &Expr) -> R<Value> {
        let v = self.expr_value(e)?;
        if let Value::Number(x) = v {
            if !x.is_finite() {
                return Err(Diagnostic::error(
                    "blk::number",
                    format!("this expression is {}, not a finite number", fmt_non_finite(x)),
                )
                .label(e.span, "not finite")
                .help("numbers must stay within ±1.8e308; check for a division by zero, an overflow or the root or log of a negative number")
                .into());
            }
        }
        Ok(v)
    }

    fn expr_value(&mut self, e: &Expr) -> R<Value> {
        match &e.kind {
            ExprKind::Number(x) => Ok(Value::Number(*x)),
            ExprKind::Str(s) => Ok(Value::Str(s.clone())),
            ExprKind::Name(n) => self.lookup(n, e.span),
            ExprKind::Tuple(items) if items.len() == 3 => {
                let mut c = [0.0; 3];
                for (k, it) in items.iter().enumerate() {
                    let v = self.expr(it)?;
                    c[k] = self.number(&v, it.span)?;
                }
                Ok(Value::Point3(glam::DVec3::from(c)))
            }
            ExprKind::Tuple(items) => {
                if items.len() != 2 {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!("a point has 2 or 3 coordinates, found {}", items.len()),
                    )
                    .label(e.span, "expected a point like (0, 1)")
                    .help("points are written (x, y) or (x, y, z)")
                    .into());
                }
                let x = self.expr(&items[0])?;
                let y = self.expr(&items[1])?;
                Ok(Value::Point(DVec2::new(
                    self.number(&x, items[0].span)?,
                    self.number(&y, items[1].span)?,
                )))
            }
            ExprKind::List(items) => {
                let mut out = Vec::with_capacity(items.len());
                let mut diags = Vec::new();
                for it in items {
                    match self.expr(it) {
                        Ok(v) => out.push(v),
                        Err(Fail::Diags(d)) => diags.extend(d),
                        Err(Fail::Poisoned) => return Err(Fail::Poisoned),
                    }
                }
                if !diags.is_empty() {
                    return Err(Fail::Diags(diags));
                }
                Ok(Value::List(out))
            }
            ExprKind::Neg(inner) => {
                let v = self.expr(inner)?;
                match v {
                    Value::Number(x) => Ok(Value::Number(-x)),
                    Value::Point(p) => Ok(Value::Point(-p)),
                    other => Err(type_error(
                        "a number or a point",
                        &other,
                        inner.span,
                        "cannot be negated",
                    )),
                }
            }
            ExprKind::Binary(op, l, r) => {
                let lv = self.expr(l)?;
                let rv = self.expr(r)?;
                binary(*op, lv, rv, l.span, r.span, e.span)
            }
            ExprKind::Call(call) => self.call(call),
            ExprKind::Member(obj, field) => {
                let v = self.expr(obj)?;
                self.member(v, obj.span, &field.name, field.span)
            }
            ExprKind::Index(obj, idx) => {
                let v = self.expr(obj)?;
                let iv = self.expr(idx)?;
                let i = self.index_number(&iv, idx.span)?;
                match v {
                    Value::List(items) => items.get(i).cloned().ok_or_else(|| {
                        Diagnostic::error(
                            "blk::index",
                            format!("index {i} is out of range for a list of {}", items.len()),
                        )
                        .label(idx.span, "out of range")
                        .help(format!(
                            "valid indices are 0..{}",
                            items.len().saturating_sub(1)
                        ))
                        .into()
                    }),
                    Value::Block3(name) if i < 12 => Ok(Value::Edge(name, i)),
                    Value::Block(name) => {
                        let sides = self
                            .blocks
                            .get(name.as_str())
                            .map(|b| b.spec.corners.len())
                            .unwrap_or(4);
                        if i < sides {
                            Ok(Value::Edge(name, i))
                        } else {
                            Err(Diagnostic::error(
                                "blk::index",
                                format!("block {name} has edges 0..{}, not {i}", sides - 1),
                            )
                            .label(idx.span, "no such edge")
                            .help("edge k runs from corner k to corner k+1")
                            .into())
                        }
                    }
                    other => Err(type_error(
                        "a list or a block",
                        &other,
                        obj.span,
                        "cannot be indexed",
                    )),
                }
            }
        }
    }

    fn number(&self, v: &Value, span: Span) -> R<f64> {
        match v {
            Value::Number(x) => Ok(*x),
            other => Err(type_error("a number", other, span, "")),
        }
    }

    fn index_number(&self, v: &Value, span: Span) -> R<usize> {
        let x = self.number(v, span)?;
        if x < 0.0 || x.fract() != 0.0 {
            return Err(Diagnostic::error(
                "blk::index",
                format!("index must be a whole number ≥ 0, found {}", fmt_num(x)),
            )
            .label(span, "not a valid index")
            .help("indices count from 0")
            .into());
        }
        Ok(x as usize)
    }

    fn point(&self, v: &Value, span: Span) -> R<DVec2> {
        match v {
            Value::Point(p) => Ok(*p),
            other => Err(Diagnostic::error(
                "blk::type",
                format!("expected a point like (0, 1), found {}", other.type_name()),
            )
            .label(span, "expected a point like (0, 1)")
            .help("points are written (x, y)")
            .into()),
        }
    }

    /// Whole non-negative numbers (division numbers).
    fn division_list(
        &mut self,
        e: &Expr,
        what: &str,
        len: Option<usize>,
    ) -> R<(Vec<u32>, Vec<Span>)> {
        let items: Vec<&Expr> = match &e.kind {
            ExprKind::List(items) => items.iter().collect(),
            _ => {
                let v = self.expr(e)?;
                return match v {
                    Value::List(vals) => {
                        let mut out = vec![];
                        for x in &vals {
                            out.push(division_number(x, e.span, what)?);
                        }
                        check_len(&out, len, e.span, what)?;
                        Ok((out, vec![e.span; vals.len()]))
                    }
                    other => Err(type_error(
                        "a list of division numbers like [4, 3, 1]",
                        &other,
                        e.span,
                        "",
                    )),
                };
            }
        };
        let mut out = vec![];
        let mut spans = vec![];
        let mut diags = vec![];
        for it in items {
            match self.expr(it) {
                Ok(v) => match division_number(&v, it.span, what) {
                    Ok(n) => {
                        out.push(n);
                        spans.push(it.span);
                    }
                    Err(Fail::Diags(d)) => diags.extend(d),
                    Err(p) => return Err(p),
                },
                Err(Fail::Diags(d)) => diags.extend(d),
                Err(p) => return Err(p),
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        check_len(&out, len, e.span, what)?;
        Ok((out, spans))
    }

    fn call(&mut self, call: &Call) -> R<Value> {
        let name = call.func.name.as_str();
        if name == "field" {
            // kept unevaluated: x and y are bound where the field is used
            return match call.args.as_slice() {
                [a] if a.name.is_none() => {
                    // evaluate once at the origin to report errors here
                    self.eval_field(&a.value, DVec2::ZERO)?;
                    Ok(Value::Field(Rc::new(a.value.clone())))
                }
                _ => Err(Diagnostic::error(
                    "blk::arity",
                    "`field` takes one expression in x and y",
                )
                .label(call.span, "expected field(expression)")
                .help("write e.g. field(0.02 + 0.1 * y)")
                .into()),
            };
        }
        let mut pos = Vec::new();
        let mut named: BTreeMap<String, (Value, Span, Span)> = BTreeMap::new();
        let mut diags = Vec::new();
        for a in &call.args {
            match self.expr(&a.value) {
                Ok(v) => match &a.name {
                    Some(n) => {
                        named.insert(n.name.clone(), (v, a.value.span, n.span));
                    }
                    None => pos.push((v, a.value.span)),
                },
                Err(Fail::Diags(d)) => diags.extend(d),
                Err(p) => return Err(p),
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        let arity = |n: usize, form: &str| -> R<()> {
            if pos.len() != n {
                Err(Diagnostic::error(
                    "blk::arity",
                    format!(
                        "`{name}` takes {n} argument{}, found {}",
                        if n == 1 { "" } else { "s" },
                        pos.len()
                    ),
                )
                .label(call.span, format!("expected {form}"))
                .help(format!("write {form}"))
                .into())
            } else {
                Ok(())
            }
        };
        let unknown_named = |allowed: &[&str]| -> R<()> {
            for (k, (_, _, ns)) in &named {
                if !allowed.contains(&k.as_str()) {
                    let mut d = Diagnostic::error(
                        "blk::argument",
                        format!("`{name}` has no argument `{k}`"),
                    )
                    .label(*ns, "unknown argument");
                    d = match did_you_mean(k, allowed.iter().copied()) {
                        Some(s) => d.help(format!("did you mean `{s}`?")),
                        None if allowed.is_empty() => {
                            d.help(format!("`{name}` takes no named arguments"))
                        }
                        None => d.help(format!("`{name}` takes {}", allowed.join(", "))),
                    };
                    return Err(d.into());
                }
            }
            Ok(())
        };
        match name {
            "box" | "hex" | "extrude" => self.call3(name, &pos, &named, call.span),
            "quad" | "polygon" => {
                if name == "quad" {
                    arity(4, "quad((x0, y0), (x1, y1), (x2, y2), (x3, y3))")?;
                } else if pos.len() < 3 {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!("a polygon needs at least 3 corners, found {}", pos.len()),
                    )
                    .label(call.span, "too few corners")
                    .help("write polygon((x0, y0), (x1, y1), (x2, y2), ...) counter-clockwise")
                    .into());
                } else if pos.len() > 32 {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!("a polygon has at most 32 corners, found {}", pos.len()),
                    )
                    .label(call.span, "too many corners")
                    .help("split the region into several blocks")
                    .into());
                }
                unknown_named(&[])?;
                let mut c = vec![DVec2::ZERO; pos.len()];
                let mut diags = vec![];
                for (k, (v, sp)) in pos.iter().enumerate() {
                    match self.point(v, *sp) {
                        Ok(p) => c[k] = p,
                        Err(Fail::Diags(d)) => diags.extend(d),
                        Err(p) => return Err(p),
                    }
                }
                if !diags.is_empty() {
                    return Err(Fail::Diags(diags));
                }
                Ok(Value::Shape(c.to_vec()))
            }
            "uniform" | "graded" | "nodes" | "arc" | "line" => {
                let mut em = EdgeMesh::default();
                let allowed: &[&str] = match name {
                    "arc" => &["through", "ratio", "nodes"],
                    "line" => &["ratio", "nodes"],
                    "graded" => &["ratio"],
                    "nodes" => &[],
                    _ => &[],
                };
                unknown_named(allowed)?;
                let mut ratio: Option<(Value, Span)> =
                    named.get("ratio").map(|(v, s, _)| (v.clone(), *s));
                let mut list: Option<(Value, Span)> =
                    named.get("nodes").map(|(v, s, _)| (v.clone(), *s));
                match name {
                    "uniform" => arity(0, "uniform()")?,
                    "line" => arity(0, "line(ratio = 2) or line(nodes = [...])")?,
                    "graded" => {
                        if ratio.is_none() {
                            arity(1, "graded(2.0)")?;
                            ratio = Some(pos[0].clone());
                        } else {
                            arity(0, "graded(ratio = 2.0)")?;
                        }
                    }
                    "nodes" => {
                        arity(1, "nodes([0, 0.2, 0.5, 1])")?;
                        list = Some(pos[0].clone());
                    }
                    _ => {
                        let (v, s) = match named.get("through") {
                            Some((v, s, _)) => {
                                arity(0, "arc(through = (x, y))")?;
                                (v.clone(), *s)
                            }
                            None => {
                                arity(1, "arc((x, y))")?;
                                pos[0].clone()
                            }
                        };
                        em.shape = match v {
                            // 3D block edges: an arc through (x, y, z)
                            Value::Point3(through) => Shape::Arc3 { through },
                            v => Shape::Arc {
                                through: self.point(&v, s)?,
                            },
                        };
                    }
                }
                if let Some((v, sp)) = ratio {
                    let r = self.number(&v, sp)?;
                    if !(r.is_finite() && r > 0.0) {
                        return Err(Diagnostic::error(
                            "blk::edge-mesh",
                            format!("grading ratio must be positive, found {}", fmt_num(r)),
                        )
                        .label(sp, "not a positive ratio")
                        .help("ratio = last cell length / first cell length, e.g. 2 or 0.5")
                        .into());
                    }
                    em.distribution = Distribution::Geometric { ratio: r };
                }
                if let Some((v, sp)) = list {
                    let Value::List(items) = v else {
                        return Err(type_error(
                            "a list of parameters like [0, 0.3, 1]",
                            &v,
                            sp,
                            "",
                        ));
                    };
                    let mut ts = vec![];
                    for it in &items {
                        ts.push(self.number(it, sp)?);
                    }
                    let ok = ts.first() == Some(&0.0)
                        && ts.last() == Some(&1.0)
                        && ts.windows(2).all(|w| w[1] > w[0]);
                    if !ok {
                        return Err(Diagnostic::error(
                            "blk::edge-mesh",
                            "explicit node parameters must start at 0, end at 1 and increase strictly",
                        )
                        .label(sp, "not an increasing list from 0 to 1")
                        .help("e.g. nodes([0, 0.1, 0.3, 0.6, 1]) for 4 divisions")
                        .into());
                    }
                    em.distribution = Distribution::Explicit(ts);
                }
                Ok(Value::EdgeMesh(em))
            }
            "sqrt" | "sin" | "cos" | "tan" | "abs" | "round" | "floor" | "ceil" => {
                arity(1, &format!("{name}(x)"))?;
                unknown_named(&[])?;
                let x = self.number(&pos[0].0, pos[0].1)?;
                let y = match name {
                    "sqrt" => {
                        if x < 0.0 {
                            return Err(Diagnostic::error(
                                "blk::domain",
                                format!("sqrt of a negative number ({})", fmt_num(x)),
                            )
                            .label(pos[0].1, "negative")
                            .help("sqrt needs x ≥ 0")
                            .into());
                        }
                        x.sqrt()
                    }
                    // angles in degrees, as engineers give them
                    "sin" => x.to_radians().sin(),
                    "cos" => x.to_radians().cos(),
                    "tan" => x.to_radians().tan(),
                    "abs" => x.abs(),
                    "round" => x.round(),
                    "floor" => x.floor(),
                    _ => x.ceil(),
                };
                Ok(Value::Number(y))
            }
            "atan2" => {
                arity(2, "atan2(y, x)")?;
                unknown_named(&[])?;
                let y = self.number(&pos[0].0, pos[0].1)?;
                let x = self.number(&pos[1].0, pos[1].1)?;
                Ok(Value::Number(y.atan2(x).to_degrees()))
            }
            "min" | "max" => {
                unknown_named(&[])?;
                let mut xs = vec![];
                for (v, s) in &pos {
                    match v {
                        Value::List(items) => {
                            for it in items {
                                xs.push(self.number(it, *s)?);
                            }
                        }
                        _ => xs.push(self.number(v, *s)?),
                    }
                }
                if xs.is_empty() {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!("`{name}` needs at least one number"),
                    )
                    .label(call.span, "no numbers")
                    .help(format!("write {name}(a, b) or {name}([a, b, c])"))
                    .into());
                }
                let r = if name == "min" {
                    xs.iter().cloned().fold(f64::INFINITY, f64::min)
                } else {
                    xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                };
                Ok(Value::Number(r))
            }
            "blocking" => {
                unknown_named(&["vertices", "quads", "dims", "fixed"])?;
                arity(0, "blocking(vertices = [...], quads = [...], dims = [...])")?;
                let get = |k: &str| named.get(k).map(|(v, s, _)| (v.clone(), *s));
                let need = |k: &str| -> R<(Value, Span)> {
                    get(k).ok_or_else(|| {
                        Fail::from(
                            Diagnostic::error("blk::argument", format!("`blocking` needs `{k} = [...]`"))
                                .label(call.span, format!("no {k}"))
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
                    vertices.push(self.point(v, vspan)?);
                }
                let Value::List(qs) = qs else {
                    return Err(type_error(
                        "a list of quads like [[0, 1, 4, 3]]",
                        &qs,
                        qspan,
                        "",
                    ));
                };
                let idx = |v: &Value| -> R<Vec<usize>> {
                    match v {
                        Value::List(items) => {
                            items.iter().map(|x| self.index_number(x, qspan)).collect()
                        }
                        other => Err(type_error("a list of vertex indices", other, qspan, "")),
                    }
                };
                let mut quads = vec![];
                for q in &qs {
                    let c = idx(q)?;
                    if c.len() != 4 {
                        return Err(Diagnostic::error(
                            "blk::arity",
                            format!("a sub-block has 4 corners, found {}", c.len()),
                        )
                        .label(qspan, "expected [v0, v1, v2, v3]")
                        .help("list each sub-block's vertex indices counter-clockwise")
                        .into());
                    }
                    quads.push([c[0], c[1], c[2], c[3]]);
                }
                // dims: one number for all, [a, b] for all, or one [a, b] per quad
                let dims: Vec<[u32; 2]> = match get("dims") {
                    None => vec![[4, 4]; quads.len()],
                    Some((Value::Number(x), s)) => {
                        let n = division_number(&Value::Number(x), s, "division number")?;
                        vec![[n, n]; quads.len()]
                    }
                    Some((Value::List(items), s)) => {
                        if items.len() == 2 && items.iter().all(|x| matches!(x, Value::Number(_))) {
                            let a = division_number(&items[0], s, "division number")?;
                            let b = division_number(&items[1], s, "division number")?;
                            vec![[a, b]; quads.len()]
                        } else if items.len() == quads.len() {
                            let mut out = vec![];
                            for it in &items {
                                match it {
                                    Value::List(ab) if ab.len() == 2 => out.push([
                                        division_number(&ab[0], s, "division number")?,
                                        division_number(&ab[1], s, "division number")?,
                                    ]),
                                    other => {
                                        return Err(type_error(
                                            "[a, b] divisions of a sub-block",
                                            other,
                                            s,
                                            "",
                                        ))
                                    }
                                }
                            }
                            out
                        } else {
                            return Err(Diagnostic::error(
                                "blk::arity",
                                format!(
                                    "dims has {} entries but there are {} sub-blocks",
                                    items.len(),
                                    quads.len()
                                ),
                            )
                            .label(s, "wrong count")
                            .help("give one [a, b] per sub-block, or one [a, b] for all")
                            .into());
                        }
                    }
                    Some((other, s)) => return Err(type_error("division numbers", &other, s, "")),
                };
                let fixed = match get("fixed") {
                    None => None,
                    Some((v, _)) => Some(idx(&v)?),
                };
                let u = UserBlocking {
                    vertices,
                    quads,
                    dims,
                    fixed,
                };
                user_build(&u, call.span, true)?;
                Ok(Value::UserBlocking(Rc::new(u)))
            }
            "network" => {
                unknown_named(&["size", "transitions"])?;
                let mut names: Vec<String> = Vec::new();
                let add = |v: &Value, sp: Span, names: &mut Vec<String>| -> R<()> {
                    match v {
                        Value::Block(b) => {
                            if names.contains(b) {
                                return Err(Diagnostic::error(
                                    "blk::network",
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
                };
                for (v, sp) in &pos {
                    match v {
                        Value::List(items) => {
                            for it in items {
                                add(it, *sp, &mut names)?;
                            }
                        }
                        _ => add(v, *sp, &mut names)?,
                    }
                }
                if names.is_empty() {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        "a network needs at least one block",
                    )
                    .label(call.span, "no blocks")
                    .help("write network(A, B, C)")
                    .into());
                }
                if let Some((v, sp, _)) = named.get("size") {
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
                    self.network_sizes.insert(names.join(","), (v.clone(), *sp));
                } else {
                    self.network_sizes.remove(&names.join(","));
                }
                match named.get("transitions") {
                    Some((Value::Number(r), sp, _)) => {
                        if r.is_nan() || *r <= 1.0 {
                            return Err(Diagnostic::error("blk::argument", "transitions must be a size ratio above 1")
                                .label(*sp, "not a ratio above 1")
                                .help("transitions = 1.5 inserts a transition where opposite edges want counts differing by more than 1.5×")
                                .into());
                        }
                        if !named.contains_key("size") {
                            return Err(Diagnostic::error(
                                "blk::argument",
                                "automatic transitions need a size",
                            )
                            .label(*sp, "no size field")
                            .help("write network(..., size = field(...), transitions = 1.5)")
                            .into());
                        }
                        self.network_transitions.insert(names.join(","), *r);
                    }
                    Some((other, sp, _)) => {
                        return Err(type_error("a size ratio like 1.5", other, *sp, ""))
                    }
                    None => {
                        self.network_transitions.remove(&names.join(","));
                    }
                }
                // build it now (no mesh), so errors point at this call
                self.network(&names, call.span, true)?;
                Ok(Value::Network(Rc::new(names)))
            }
            "len" => {
                arity(1, "len(list)")?;
                match &pos[0].0 {
                    Value::List(items) => Ok(Value::Number(items.len() as f64)),
                    other => Err(type_error("a list", other, pos[0].1, "")),
                }
            }
            _ => {
                if let Some(t) = template::find(name) {
                    return Err(Diagnostic::error(
                        "blk::template-use",
                        format!("`{}` is a refinement template, not a value", t.name),
                    )
                    .label(call.span, "template used as a value")
                    .help(format!(
                        "use it in a refine statement: `refine B with {}(...)`",
                        t.name
                    ))
                    .into());
                }
                let mut d = Diagnostic::error(
                    "blk::unknown-function",
                    format!("unknown function `{name}`"),
                )
                .label(call.func.span, "no such function");
                d = match did_you_mean(name, BUILTINS.iter().copied()) {
                    Some(s) => d.help(format!("did you mean `{s}`?")),
                    None => d.help(format!("functions: {}", BUILTINS.join(", "))),
                };
                Err(d.into())
            }
        }
    }

    fn edge_mesh_value(&mut self, e: &Expr) -> R<EdgeMesh> {
        match self.expr(e)? {
            Value::EdgeMesh(m) => Ok(m),
            other => Err(type_error(
                "an edge mesh like graded(2), arc((0.5, 1.2)) or nodes([...])",
                &other,
                e.span,
                "",
            )),
        }
    }

    fn define_block(
        &mut self,
        name: &str,
        name_span: Span,
        value: &Expr,
        divisions: Option<&Expr>,
        stmt_span: Span,
    ) -> R<()> {
        let shape = self.expr(value);
        if let Ok(Value::Shape3(_) | Value::Solid(_)) = &shape {
            let v = shape?;
            return self.define_block3(name, v, divisions, stmt_span);
        }
        // a shape that failed has no known number of sides: its divisions
        // are checked as numbers only (no arity error caused by the shape)
        let sides = match &shape {
            Ok(Value::Shape(c)) => Some(c.len()),
            Ok(_) => Some(4),
            Err(_) => None,
        };
        let div = divisions.map(|d| self.division_list(d, "external division number", sides));
        let corners = match shape {
            Ok(Value::Shape(c)) => c,
            Ok(other) => {
                return Err(Diagnostic::error(
                    "blk::type",
                    format!(
                        "a block is defined by quad(...), found {}",
                        other.type_name()
                    ),
                )
                .label(value.span, "not a block shape")
                .help("write `block B = quad((0, 0), (1, 0), (1, 1), (0, 1))`")
                .into())
            }
            Err(e) => {
                if let Some(Err(Fail::Diags(d2))) = div {
                    if let Fail::Diags(mut d1) = e {
                        d1.extend(d2);
                        return Err(Fail::Diags(d1));
                    }
                }
                return Err(e);
            }
        };
        check_corners(&corners, value)?;
        let (divisions, divisions_span) = match div {
            Some(Ok((n, _))) => {
                if let Some(k) = n.iter().position(|&x| x == 0) {
                    let d = divisions.map(|d| d.span).unwrap_or(stmt_span);
                    return Err(Diagnostic::error(
                        "blk::division",
                        format!("external division number N{k} is 0; a block edge needs at least one division"),
                    )
                    .label(d, "N contains 0")
                    .help("give every block edge at least 1 division")
                    .into());
                }
                (Some(n), divisions.map(|d| d.span))
            }
            Some(Err(e)) => return Err(e),
            None => (None, None),
        };
        let sides_of_block = corners.len();
        let spec = BlockSpec {
            name: name.to_string(),
            edges: vec![EdgeMesh::default(); corners.len()],
            edge_names: (0..corners.len()).map(|k| format!("edge{k}")).collect(),
            edge_named: vec![false; corners.len()],
            corners,
            divisions,
            refinement: None,
        };
        let _ = name_span;
        if !self.blocks.contains_key(name_key(name)) {
            self.block_order.push_back(name.to_string());
        }
        self.blocks.insert(
            name.to_string().into(),
            BlockState {
                spec,
                def_span: stmt_span,
                divisions_span,
                refine_span: None,
                built: None,
                variants: None,
                edge_limits: vec![EdgeLimits::default(); sides_of_block],
                name_spans: vec![None; sides_of_block],
            },
        );
        self.bindings.insert(
            name.to_string().into(),
            Binding::Value(Value::Block(name.to_string())),
        );
        Ok(())
    }

    fn block_state(&self, ident: &syntax::Ident) -> R<&BlockState> {
        match self.lookup(&ident.name, ident.span)? {
            Value::Block(b) => self.blocks.get(name_key(&b)).ok_or(Fail::Poisoned),
            other => Err(type_error("a block", &other, ident.span, "")),
        }
    }

    /// Parses the template call of `refine`/`variants`.
    fn template_args(
        &mut self,
        call: &Call,
        divisions: Option<Vec<u32>>,
        sides: usize,
    ) -> R<(Refinement, Option<Vec<Orientation>>)> {
        let name = call.func.name.as_str();
        let found = if name == "midpoint" {
            Some(template::midpoint(sides))
        } else {
            template::find(name)
        };
        let Some(def) = found else {
            let names: Vec<&str> = template::template_names();
            let mut d = Diagnostic::error(
                "blk::unknown-template",
                format!("unknown template `{name}`"),
            )
            .label(call.func.span, "no such template");
            d = match did_you_mean(name, names.iter().copied()) {
                Some(s) => d.help(format!(
                    "did you mean `{s}`? templates: {}",
                    names.join(", ")
                )),
                None => d.help(format!("templates: {}", names.join(", "))),
            };
            return Err(d.into());
        };
        if def.sides != sides {
            return Err(Diagnostic::error(
                "blk::template-sides",
                format!("template `{}` needs a {}-sided block, but this block has {sides} sides", def.name, def.sides),
            )
            .label(call.func.span, "wrong template for this block")
            .help(if sides == 4 {
                "quad blocks take pair, pair_apart, refine3, refine2, quadtree or midpoint".to_string()
            } else {
                format!("a {sides}-sided polygon block takes `midpoint(n = [...])` ({sides} radial numbers)")
            })
            .into());
        }
        let mut n_arg: Option<(Vec<u32>, Span, Vec<Span>)> = None;
        let mut choose: Option<(Objective, Span)> = None;
        let mut corner: Option<(Option<u8>, Span)> = None;
        let mut mirror: Option<(Option<bool>, Span)> = None;
        let mut min = 1u32;
        let mut diags = vec![];
        for a in &call.args {
            let Some(an) = &a.name else {
                diags.push(
                    Diagnostic::error(
                        "blk::argument",
                        format!("`{name}` takes named arguments only"),
                    )
                    .label(a.value.span, "unnamed argument")
                    .help(format!(
                        "write `{name}(n = [...])` or `{name}(choose = max_min_angle)`"
                    )),
                );
                continue;
            };
            match an.name.as_str() {
                "n" => match self.division_list(&a.value, "internal division number", None) {
                    Ok((v, spans)) => n_arg = Some((v, a.value.span, spans)),
                    Err(Fail::Diags(d)) => diags.extend(d),
                    Err(p) => return Err(p),
                },
                "choose" => {
                    let word = match &a.value.kind {
                        ExprKind::Name(w) => w.clone(),
                        _ => String::new(),
                    };
                    match Objective::parse(&word) {
                        Some(o) => choose = Some((o, a.value.span)),
                        None => diags.push(
                            Diagnostic::error("blk::argument", "unknown objective for `choose`")
                                .label(a.value.span, "not an objective")
                                .help(format!("objectives: {}", Objective::ALL.join(", "))),
                        ),
                    }
                }
                "corner" => match &a.value.kind {
                    ExprKind::Name(w) if w == "auto" => corner = Some((None, a.value.span)),
                    _ => match self
                        .expr(&a.value)
                        .and_then(|v| self.number(&v, a.value.span))
                    {
                        Ok(x) if (0.0..4.0).contains(&x) && x.fract() == 0.0 => {
                            corner = Some((Some(x as u8), a.value.span))
                        }
                        Ok(x) => diags.push(
                            Diagnostic::error(
                                "blk::argument",
                                format!("corner must be 0, 1, 2, 3 or auto, found {}", fmt_num(x)),
                            )
                            .label(a.value.span, "not a corner")
                            .help("corner = k puts the template's corner 0 at block corner k"),
                        ),
                        Err(Fail::Diags(d)) => diags.extend(d),
                        Err(p) => return Err(p),
                    },
                },
                "mirror" => match &a.value.kind {
                    ExprKind::Name(w) if w == "auto" => mirror = Some((None, a.value.span)),
                    ExprKind::Name(w) if w == "true" || w == "yes" => {
                        mirror = Some((Some(true), a.value.span))
                    }
                    ExprKind::Name(w) if w == "false" || w == "no" => {
                        mirror = Some((Some(false), a.value.span))
                    }
                    _ => match self
                        .expr(&a.value)
                        .and_then(|v| self.number(&v, a.value.span))
                    {
                        Ok(x) if x == 0.0 || x == 1.0 => {
                            mirror = Some((Some(x == 1.0), a.value.span))
                        }
                        _ => diags.push(
                            Diagnostic::error(
                                "blk::argument",
                                "mirror must be true, false or auto",
                            )
                            .label(a.value.span, "not a mirror flag")
                            .help("mirror = true reverses the template's winding"),
                        ),
                    },
                },
                "zeros" => match &a.value.kind {
                    ExprKind::Name(w) if w == "true" => min = 0,
                    ExprKind::Name(w) if w == "false" => min = 1,
                    _ => diags.push(
                        Diagnostic::error("blk::argument", "zeros must be true or false")
                            .label(a.value.span, "not a flag")
                            .help("zeros = true also considers internal numbers equal to 0"),
                    ),
                },
                other => {
                    let allowed = ["n", "choose", "corner", "mirror", "zeros"];
                    let mut d = Diagnostic::error(
                        "blk::argument",
                        format!("template `{name}` has no argument `{other}`"),
                    )
                    .label(an.span, "unknown argument");
                    d = match did_you_mean(other, allowed.iter().copied()) {
                        Some(s) => d.help(format!("did you mean `{s}`?")),
                        None => d.help("arguments: n, choose, corner, mirror, zeros"),
                    };
                    diags.push(d);
                }
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        let free = def.free_params();
        let internal = match (n_arg, choose) {
            (Some(_), Some((_, sp))) => {
                return Err(Diagnostic::error(
                    "blk::argument",
                    "give either `n` or `choose`, not both",
                )
                .label(sp, "remove this or `n`")
                .help(
                    "`n` fixes the internal numbers; `choose` picks them for the block's divisions",
                )
                .into())
            }
            (Some((v, sp, _)), None) => {
                let full_len = def.params.len();
                let n = if v.len() == free.len() {
                    def.expand(&v)
                } else if v.len() == full_len && !def.fixed.is_empty() {
                    // full vector given: fixed entries must match
                    for &(i, fv) in def.fixed {
                        if v[i] != fv {
                            return Err(Diagnostic::error(
                                "blk::template-fixed",
                                format!(
                                    "`{name}` fixes {} = {fv}, but n gives {}",
                                    def.params[i], v[i]
                                ),
                            )
                            .label(sp, "conflicting internal numbers")
                            .help(format!(
                                "give the {} free numbers [{}]",
                                free.len(),
                                free.iter()
                                    .map(|&i| def.params[i])
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ))
                            .into());
                        }
                    }
                    v.clone()
                } else {
                    let names: Vec<&str> = free.iter().map(|&i| def.params[i]).collect();
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!(
                            "`{name}` has {} internal numbers, found {}",
                            free.len(),
                            v.len()
                        ),
                    )
                    .label(sp, format!("expected [{}]", names.join(", ")))
                    .help(format!("write {name}(n = [{}])", names.join(", ")))
                    .into());
                };
                // zeros allowed only where a template can collapse them
                Internal::Given(n)
            }
            (None, Some((o, _))) => Internal::Choose { objective: o, min },
            (None, None) => {
                if divisions.is_none() {
                    return Err(Diagnostic::error(
                        "blk::argument",
                        format!("`{name}` needs internal numbers `n = [...]`, or block divisions to choose them from"),
                    )
                    .label(call.span, "no internal numbers")
                    .help(format!("write {name}(n = [...]) or give the block `divisions [N0, N1, N2, N3]`"))
                    .into());
                }
                Internal::Choose {
                    objective: Objective::MaxMinAngle,
                    min,
                }
            }
        };
        let corners: Vec<u8> = match corner {
            Some((Some(k), _)) => vec![k],
            Some((None, _)) => vec![0, 1, 2, 3],
            None => vec![0],
        };
        let mirrors: Vec<bool> = match mirror {
            Some((Some(m), _)) => vec![m],
            Some((None, _)) => vec![false, true],
            None => vec![false],
        };
        let orients: Vec<Orientation> = mirrors
            .iter()
            .flat_map(|&m| corners.iter().map(move |&c| Orientation::new(c, m, sides)))
            .collect();
        let auto = if orients.len() > 1 {
            Some(orients.clone())
        } else {
            None
        };
        Ok((
            Refinement {
                template: def,
                internal,
                orientation: orients[0],
                exact: false,
            },
            auto,
        ))
    }

    fn refine(
        &mut self,
        block: &syntax::Ident,
        call: &Call,
        stmt_span: Span,
        exact: bool,
    ) -> R<()> {
        if let Ok(Value::Block3(b)) = self.lookup(&block.name, block.span) {
            return self.refine3(&b, call, stmt_span);
        }
        let st = self.block_state(block)?.clone();
        let (mut refinement, auto) = if call.func.name == "replica" {
            (self.replica(&st, call)?, None)
        } else {
            self.template_args(call, st.spec.divisions.clone(), st.spec.corners.len())?
        };
        refinement.exact = exact;
        let def = refinement.template;
        // resolve automatic orientation: the first feasible one (or the best
        // one when choosing) in the order corner 0..3, unmirrored first
        if let Some(orients) = auto {
            let ext = st.spec.divisions.clone();
            let mut best: Option<(f64, Orientation, Internal)> = None;
            for o in orients {
                let mut spec = st.spec.clone();
                spec.refinement = Some(Refinement {
                    orientation: o,
                    ..refinement.clone()
                });
                if let Internal::Given(n) = &refinement.internal {
                    if let Some(e) = &ext {
                        if &o.to_block(&def.external_numbers(n)) != e {
                            continue;
                        }
                    }
                }
                if let Ok(b) = build::build(&spec, true) {
                    let s = b.min_block_angle;
                    if best.as_ref().is_none_or(|(bs, _, _)| s > *bs + 1e-9) {
                        best = Some((s, o, Internal::Given(b.internal.clone())));
                    }
                }
            }
            match best {
                Some((_, o, _)) => refinement.orientation = o,
                None => {
                    return Err(self.infeasible_diag(&st, def, None, call, stmt_span));
                }
            }
        }
        // validate now, so errors point at this statement
        if let (Internal::Given(n), Some(given)) = (&refinement.internal, st.spec.divisions.clone())
        {
            let ext = refinement.orientation.to_block(&def.external_numbers(n));
            if ext != given {
                return Err(self.mismatch_diag(
                    &st,
                    def,
                    refinement.orientation,
                    n,
                    ext,
                    given,
                    call,
                ));
            }
        }
        if let Internal::Choose { min, .. } = refinement.internal {
            if let Some(given) = st.spec.divisions.clone() {
                if !divisions::feasible(
                    def,
                    &refinement.orientation.from_block(&given),
                    Bounds { min },
                ) {
                    return Err(self.infeasible_diag(
                        &st,
                        def,
                        Some(refinement.orientation),
                        call,
                        stmt_span,
                    ));
                }
            }
        }
        let state = self
            .blocks
            .get_mut(name_key(&block.name))
            .ok_or(Fail::Poisoned)?;
        state.spec.refinement = Some(refinement);
        state.refine_span = Some(stmt_span);
        state.built = None;
        // build once now (without the mesh) to report invalid blockings
        // here — unless the divisions are to come from a network's chords
        let deferred = st.spec.divisions.is_none()
            && matches!(
                self.blocks
                    .get(block.name.as_str())
                    .and_then(|b| b.spec.refinement.as_ref())
                    .map(|r| &r.internal),
                Some(Internal::Choose { .. })
            );
        if !deferred {
            self.ensure_built(&block.name, true)?;
        }
        Ok(())
    }

    /// `replica(A)`: A's template and internal numbers, reflected across the
    /// edge this block shares with A (a mirror image of A's refinement, so
    /// that the pair can confine a refinement to their interface).
    fn replica(&mut self, st: &BlockState, call: &Call) -> R<Refinement> {
        let arg = match call.args.as_slice() {
            [a] if a.name.is_none() => a,
            _ => {
                return Err(Diagnostic::error(
                    "blk::arity",
                    "`replica` takes one block: replica(A)",
                )
                .label(call.span, "expected replica(A)")
                .help("name the refined neighbour whose template is mirrored onto this block")
                .into())
            }
        };
        let Value::Block(other) = self.expr(&arg.value)? else {
            return Err(type_error(
                "a block",
                &self.expr(&arg.value)?,
                arg.value.span,
                "",
            ));
        };
        let a = self
            .blocks
            .get(name_key(&other))
            .ok_or(Fail::Poisoned)?
            .clone();
        // A's resolved refinement (with chosen internal numbers)
        let built = self.ensure_built(&other, true)?;
        let Some(ar) = a.spec.refinement.clone() else {
            return Err(Diagnostic::error(
                "blk::replica",
                format!("block {other} has no template to mirror"),
            )
            .label(arg.value.span, "not refined")
            .help(format!(
                "refine {other} first, e.g. `refine {other} with pair(...)`"
            ))
            .into());
        };
        let (ka, kb) = (a.spec.corners.len(), st.spec.corners.len());
        // relative to the two blocks' extent (and the coordinates' precision)
        let corners: Vec<DVec2> = a
            .spec
            .corners
            .iter()
            .chain(&st.spec.corners)
            .copied()
            .collect();
        let (lo, hi) = corners.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let far = corners
            .iter()
            .map(|p| p.abs().max_element())
            .fold(0.0, f64::max);
        let tol = 1e-9 * (hi - lo).max_element() + 64.0 * f64::EPSILON * far;
        let same = |p: DVec2, q: DVec2| (p - q).length() <= tol;
        let mut shared = None;
        for k in 0..ka {
            for j in 0..kb {
                let (a0, a1) = (a.spec.corners[k], a.spec.corners[(k + 1) % ka]);
                let (b0, b1) = (st.spec.corners[j], st.spec.corners[(j + 1) % kb]);
                if same(a0, b1) && same(a1, b0) {
                    shared = Some((k, j));
                }
            }
        }
        let Some((k, j)) = shared else {
            return Err(Diagnostic::error(
                "blk::replica",
                format!("blocks {other} and {} share no edge", st.spec.name),
            )
            .label(arg.value.span, "not a neighbour")
            .label(st.def_span, "this block")
            .help("a replica mirrors a template across a shared edge; the blocks must meet edge to edge")
            .into());
        };
        if ka != kb {
            return Err(Diagnostic::error(
                "blk::replica",
                "a replica needs a block with as many sides",
            )
            .label(arg.value.span, "different number of sides")
            .help("mirror onto a block of the same kind")
            .into());
        }
        // reflection across the shared edge: A's corner i ↦ B's corner j+1+k−i
        let oa = ar.orientation;
        let n = kb as i64;
        let corner = (j as i64 + 1 + k as i64 - oa.corner as i64).rem_euclid(n) as u8;
        Ok(Refinement {
            template: ar.template,
            internal: Internal::Given(built.internal.clone()),
            orientation: Orientation::new(corner, !oa.mirror, kb),
            exact: false,
        })
    }

    fn variants(&mut self, block: &syntax::Ident, call: &Call) -> R<()> {
        let st = self.block_state(block)?.clone();
        if st.spec.divisions.is_none() {
            return Err(Diagnostic::error(
                "blk::no-divisions",
                format!(
                    "`variants` needs block {}'s external divisions",
                    st.spec.name
                ),
            )
            .label(block.span, "no divisions")
            .help("give the block `divisions [N0, N1, N2, N3]`")
            .into());
        }
        let (refinement, auto) =
            self.template_args(call, st.spec.divisions.clone(), st.spec.corners.len())?;
        if auto.is_some() {
            return Err(Diagnostic::error(
                "blk::argument",
                "`variants` takes one orientation, not `auto`",
            )
            .label(call.span, "automatic orientation")
            .help("give corner = k (and mirror = true) explicitly")
            .into());
        }
        let min = match refinement.internal {
            Internal::Choose { min, .. } => min,
            Internal::Given(_) => {
                return Err(Diagnostic::error(
                    "blk::argument",
                    "`variants` enumerates internal numbers; do not give `n`",
                )
                .label(call.span, "n given")
                .help(format!(
                    "write `variants {} with {}()`",
                    st.spec.name, refinement.template.name
                ))
                .into())
            }
        };
        let def = refinement.template;
        let orient = refinement.orientation;
        let fam = match build::family(&st.spec, def, orient, min) {
            Ok(f) => Rc::new(f),
            Err(BuildError::Infeasible { .. }) => {
                return Err(self.infeasible_diag(&st, def, Some(orient), call, call.span));
            }
            Err(e) => return Err(build_diag(&st, e).into()),
        };
        let table = family_table(&fam, 200);
        self.emit(&table);
        if let Some(s) = self.blocks.get_mut(name_key(&block.name)) {
            s.variants = Some(fam);
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn mismatch_diag(
        &self,
        st: &BlockState,
        def: &TemplateDef,
        orient: Orientation,
        n: &[u32],
        ext: Vec<u32>,
        given: Vec<u32>,
        call: &Call,
    ) -> Fail {
        let diffs: Vec<String> = (0..4)
            .filter(|&k| ext[k] != given[k])
            .map(|k| {
                let te = (0..4u8)
                    .find(|&e| orient.block_edge(e).0 as usize == k)
                    .unwrap_or(0) as usize;
                let f = def
                    .external_formula(te)
                    .replacen(&format!("N{te}"), &format!("N{k}"), 1);
                let vals: Vec<String> =
                    def.external[te].iter().map(|&i| n[i].to_string()).collect();
                format!(
                    "{f} = {} = {} (block has {})",
                    vals.join(" + "),
                    ext[k],
                    given[k]
                )
            })
            .collect();
        let mut d = Diagnostic::error(
            "blk::divisions-mismatch",
            format!(
                "{}(n = {}) gives external divisions {} but block {} has divisions {}",
                def.name,
                fmt_list(n),
                fmt_list(&ext),
                st.spec.name,
                fmt_list(&given)
            ),
        )
        .label(call.span, diffs.join("; "));
        if let Some(s) = st.divisions_span {
            d = d.label(s, "block divisions given here");
        }
        d.help(format!(
            "change n, drop it to let blk choose (`{}(choose = max_min_angle)`), or change the block's divisions to {}",
            def.name,
            fmt_list(&ext)
        ))
        .into()
    }

    fn infeasible_diag(
        &self,
        st: &BlockState,
        def: &TemplateDef,
        orient: Option<Orientation>,
        call: &Call,
        stmt_span: Span,
    ) -> Fail {
        let given = st.spec.divisions.clone().unwrap_or_default();
        let o = orient.unwrap_or_default();
        let t: Vec<i64> = o.from_block(&given).iter().map(|&x| x as i64).collect();
        let relations = relation_failures(def, &t);
        let mut msg = format!(
            "no internal division numbers of `{}` ({}) fit block {}'s divisions {}",
            def.name,
            if orient.is_some() {
                o.to_string()
            } else {
                "any orientation".to_string()
            },
            st.spec.name,
            fmt_list(&given)
        );
        if !relations.is_empty() {
            msg.push_str(&format!(": {}", relations.join("; ")));
        }
        let mut d = Diagnostic::error("blk::infeasible", msg)
            .label(call.span, "infeasible for these divisions");
        if let Some(s) = st.divisions_span {
            d = d.label(s, "external divisions");
        }
        let _ = stmt_span;
        let mut help = vec![];
        // other orientations and templates that fit as they are
        let fits: Vec<String> = template::TEMPLATES
            .iter()
            .flat_map(|t| Orientation::all(given.len()).map(move |o| (*t, o)))
            .filter(|(t, o)| {
                t.sides == given.len()
                    && divisions::feasible(t, &o.from_block(&given), Bounds { min: 1 })
            })
            .map(|(t, o)| format!("{}({o})", t.name))
            .take(4)
            .collect();
        if !fits.is_empty() {
            help.push(format!(
                "these fit the divisions as they are: {}",
                fits.join(", ")
            ));
        }
        if let Some((dist, near)) =
            divisions::nearest_feasible(def, o, &given, Bounds { min: 1 }, 6)
        {
            let list: Vec<String> = near.iter().take(4).map(|n| fmt_list(n)).collect();
            help.push(format!(
                "nearest feasible divisions for {}({o}) (total change {dist}): {}",
                def.name,
                list.join(" or ")
            ));
        }
        if help.is_empty() {
            help.push("change the block's divisions".into());
        }
        d.help(help.join("\n")).into()
    }

    /// Runs `f` with the mesh built also under `blk check`: for a member
    /// only the mesh can answer (node count, element quality).
    fn with_mesh<T>(&mut self, f: impl FnOnce(&mut Self) -> R<T>) -> R<T> {
        let check = std::mem::replace(&mut self.options.check_only, false);
        let r = f(self);
        self.options.check_only = check;
        r
    }

    /// Builds (or reuses) a block; maps build errors to diagnostics.
    fn ensure_built(&mut self, name: &str, check_only: bool) -> R<Rc<Built>> {
        let st = self.blocks.get(name_key(name)).ok_or(Fail::Poisoned)?;
        let check_only = check_only || self.options.check_only;
        if let Some(b) = &st.built {
            if b.mesh.is_some() || check_only {
                return Ok(b.clone());
            }
        }
        match build::build(&st.spec, check_only) {
            Ok(b) => {
                // hard bounds from `edge B[k] >= n` / `<= n`
                for (k, lim) in st.edge_limits.iter().enumerate() {
                    let n = b.external.get(k).copied().unwrap_or(0);
                    let bad = match (lim.min, lim.max) {
                        (Some((m, sp)), _) if n < m => Some((sp, format!(">= {m}"))),
                        (_, Some((m, sp))) if n > m => Some((sp, format!("<= {m}"))),
                        _ => None,
                    };
                    if let Some((sp, rel)) = bad {
                        return Err(Diagnostic::error(
                            "blk::edge-bound",
                            format!("edge {name}[{k}] has {n} divisions, but it must be {rel}"),
                        )
                        .label(sp, format!("{name}[{k}] {rel}"))
                        .label(st.refine_span.or(st.divisions_span).unwrap_or(st.def_span), format!("this gives {n}"))
                        .help("change the divisions or internal numbers, or put the block in a network so the numbers can be assigned")
                        .into());
                    }
                }
                let b = Rc::new(b);
                if let Some(st) = self.blocks.get_mut(name_key(name)) {
                    st.built = Some(b.clone());
                }
                Ok(b)
            }
            Err(e) => Err(build_diag(st, e).into()),
        }
    }

    fn member(&mut self, v: Value, obj_span: Span, field: &str, field_span: Span) -> R<Value> {
        match v {
            Value::Point(p) => match field {
                "x" => Ok(Value::Number(p.x)),
                "y" => Ok(Value::Number(p.y)),
                _ => Err(no_member("a point", field, field_span, &["x", "y"])),
            },
            Value::List(items) if field == "len" => Ok(Value::Number(items.len() as f64)),
            Value::Variants(f) => {
                let pick = |i: Option<usize>| -> R<Value> {
                    let i = i.ok_or_else(|| {
                        Fail::from(
                            Diagnostic::error("blk::member", "no variant of this family can be placed")
                                .label(field_span, "no valid variant")
                                .help("every variant has an inverted sub-block; change the block's divisions"),
                        )
                    })?;
                    Ok(Value::List(
                        f.variants[i]
                            .internal
                            .iter()
                            .map(|&x| Value::Number(x as f64))
                            .collect(),
                    ))
                };
                match field {
                    "best" => pick(f.best),
                    "worst" => pick(f.worst),
                    "count" => Ok(Value::Number(f.variants.len() as f64)),
                    "best_angle" => Ok(Value::Number(
                        f.best
                            .and_then(|i| f.variants[i].min_block_angle_deg)
                            .unwrap_or(f64::NAN),
                    )),
                    "worst_angle" => Ok(Value::Number(
                        f.worst
                            .and_then(|i| f.variants[i].min_block_angle_deg)
                            .unwrap_or(f64::NAN),
                    )),
                    _ => Err(no_member(
                        "a variant family",
                        field,
                        field_span,
                        &["best", "worst", "count", "best_angle", "worst_angle"],
                    )),
                }
            }
            Value::Block(name) => self.block_member(&name, obj_span, field, field_span),
            Value::Network(names) => self.network_member(&names, obj_span, field, field_span),
            Value::UserBlocking(u) => self.user_blocking_member(&u, obj_span, field, field_span),
            Value::Block3(_) | Value::Solid(_) => self.member3(&v, obj_span, field, field_span),
            Value::Point3(p) => match field {
                "x" => Ok(Value::Number(p.x)),
                "y" => Ok(Value::Number(p.y)),
                "z" => Ok(Value::Number(p.z)),
                _ => Err(no_member("a 3D point", field, field_span, &["x", "y", "z"])),
            },
            other => Err(type_error(
                "a block or a point",
                &other,
                obj_span,
                "has no members",
            )),
        }
    }

    fn block_member(
        &mut self,
        name: &str,
        obj_span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        let _ = obj_span;
        let st = self
            .blocks
            .get(name_key(name))
            .ok_or(Fail::Poisoned)?
            .clone();
        let num = |x: f64| Ok(Value::Number(x));
        let list = |xs: &[u32]| {
            Ok(Value::List(
                xs.iter().map(|&x| Value::Number(x as f64)).collect(),
            ))
        };
        // a polygon has fewer corners and edges than the names offer
        let sides = st.spec.corners.len();
        let out_of_range = |what: &str| -> Fail {
            Diagnostic::error(
                "blk::member",
                format!(
                    "block {name} has {sides} {what}s, numbered 0..{}",
                    sides.saturating_sub(1)
                ),
            )
            .label(field_span, format!("no such {what}"))
            .help(format!("use {what} numbers below {sides}"))
            .into()
        };
        // corners and given divisions need no build
        match field {
            "C0" | "C1" | "C2" | "C3" => {
                let k = (field.as_bytes()[1] - b'0') as usize;
                return st
                    .spec
                    .corners
                    .get(k)
                    .map(|&p| Value::Point(p))
                    .ok_or_else(|| out_of_range("corner"));
            }
            "corners" => {
                return Ok(Value::List(
                    st.spec.corners.iter().map(|&p| Value::Point(p)).collect(),
                ))
            }
            "variants" => {
                return match &st.variants {
                    Some(f) => Ok(Value::Variants(f.clone())),
                    None => Err(Diagnostic::error(
                        "blk::member",
                        format!("block {name} has no variant family yet"),
                    )
                    .label(field_span, "no family")
                    .help(format!("run `variants {name} with pair()` first"))
                    .into()),
                }
            }
            _ => {}
        }
        let needs_mesh = matches!(
            field,
            "nodes" | "min_element_angle" | "max_element_angle" | "min_scaled_jacobian"
        );
        let b = if needs_mesh {
            self.with_mesh(|s| s.ensure_built(name, false))?
        } else {
            self.ensure_built(name, true)?
        };
        match field {
            "N" => list(&b.external),
            "N0" | "N1" | "N2" | "N3" => {
                let k = (field.as_bytes()[1] - b'0') as usize;
                match b.external.get(k) {
                    Some(&n) => num(n as f64),
                    None => Err(out_of_range("edge")),
                }
            }
            "n" => list(&b.internal),
            "elements" => num(b.elements() as f64),
            "nodes" => num(b.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0) as f64),
            "min_block_angle" => num(b.min_block_angle),
            "min_element_angle" => num(b
                .quality
                .map(|q| q.min_element_angle_deg)
                .unwrap_or(f64::NAN)),
            "max_element_angle" => num(b
                .quality
                .map(|q| q.max_element_angle_deg)
                .unwrap_or(f64::NAN)),
            "min_scaled_jacobian" => {
                num(b.quality.map(|q| q.min_scaled_jacobian).unwrap_or(f64::NAN))
            }
            "singular" => Ok(Value::List(
                b.singular().iter().map(|s| Value::Point(s.2)).collect(),
            )),
            "n_regular" => num(build::n_regular(&b.external) as f64),
            _ => {
                if let Some(i) = b.internal_index(field) {
                    return num(b.internal[i] as f64);
                }
                if let Some(v) = b
                    .blocking
                    .vertices
                    .iter()
                    .position(|v| v.name.split('=').any(|n| n == field))
                {
                    return Ok(Value::Point(b.positions[v]));
                }
                let mut fields: Vec<&str> = vec![
                    "N",
                    "N0",
                    "N1",
                    "N2",
                    "N3",
                    "n",
                    "elements",
                    "nodes",
                    "singular",
                    "min_block_angle",
                    "min_element_angle",
                    "max_element_angle",
                    "min_scaled_jacobian",
                    "n_regular",
                    "corners",
                ];
                let names: Vec<String> =
                    b.blocking.vertices.iter().map(|v| v.name.clone()).collect();
                fields.extend(names.iter().map(|s| s.as_str()));
                Err(no_member("a block", field, field_span, &fields))
            }
        }
    }

    /// Text form of a value.
    fn show(&mut self, v: &Value) -> R<String> {
        Ok(match v {
            Value::Number(x) => fmt_num(*x),
            Value::Str(s) => format!("{s:?}"),
            Value::Point(p) => fmt_point(*p),
            Value::List(items) => {
                let mut parts = vec![];
                for it in items {
                    parts.push(self.show(it)?);
                }
                format!("[{}]", parts.join(", "))
            }
            Value::EdgeMesh(m) => describe_edge_mesh(m),
            Value::Shape(c) => shape_text(c),
            Value::Block(name) => format!("block {name}"),
            Value::Edge(b, k) => format!("edge {b}[{k}]"),
            Value::Variants(f) => family_table(f, usize::MAX),
            Value::Network(names) => format!("network({})", names.join(", ")),
            Value::UserBlocking(u) => format!(
                "blocking of {} vertices and {} sub-blocks",
                u.vertices.len(),
                u.quads.len()
            ),
            Value::Field(_) => "field(…)".to_string(),
            Value::Point3(p) => format!("({}, {}, {})", fmt_num(p.x), fmt_num(p.y), fmt_num(p.z)),
            Value::Shape3(c) => format!(
                "hex({})",
                c.iter()
                    .map(|p| format!("({}, {}, {})", fmt_num(p.x), fmt_num(p.y), fmt_num(p.z)))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Value::Block3(name) => format!("3D block {name}"),
            Value::Solid(s) => format!("3D mesh {} ({} hexes)", s.name, s.elements()),
        })
    }

    /// What the REPL shows after `block B = ...`: the full description when
    /// the block can be built as it is, else its shape (a template may follow).
    fn echo_block(&mut self, name: &str) -> String {
        if self.blocks3.contains_key(name_key(name)) {
            return self.echo3(name);
        }
        if let Ok(text) = self.describe_block(name) {
            return text;
        }
        let st = &self.blocks[name_key(name)];
        let div = st
            .spec
            .divisions
            .as_ref()
            .map(|d| format!(" divisions {}", fmt_list(d)))
            .unwrap_or_default();
        format!(
            "block {name} = {}{div} (not meshed yet: refine it with a template)",
            shape_text(&st.spec.corners)
        )
    }

    /// The `print B` text.
    fn describe_block(&mut self, name: &str) -> R<String> {
        let b = self.ensure_built(name, false)?;
        let st = &self.blocks[name_key(name)];
        let mut s = String::new();
        let orient = if b.template.name == "regular" {
            String::new()
        } else {
            format!(" ({})", b.orientation)
        };
        s.push_str(&format!("block {name}: {}{orient}\n", b.template.name));
        s.push_str(&format!("  external N = {}\n", fmt_list(&b.external)));
        s.push_str(&format!("  internal n = {}", fmt_list(&b.internal)));
        if let Some(c) = b.variants_considered {
            let obj = match &st.spec.refinement {
                Some(Refinement {
                    internal: Internal::Choose { objective, .. },
                    ..
                }) => objective.name(),
                _ => Objective::MaxMinAngle.name(),
            };
            s.push_str(&format!("  (chosen by {obj} from {c} variants)"));
        }
        s.push('\n');
        let nodes = b.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0);
        s.push_str(&format!(
            "  elements {}, nodes {}, sub-blocks {}, block vertices {}\n",
            b.elements(),
            nodes,
            b.blocking.sub_blocks.len(),
            b.blocking.vertices.len()
        ));
        let sing = b.singular();
        if sing.is_empty() {
            s.push_str("  singular: none\n");
        } else {
            let parts: Vec<String> = sing
                .iter()
                .map(|(v, val, p)| {
                    format!(
                        "{} ({val}-valent) at {}",
                        b.blocking.vertex(*v).name,
                        fmt_point(*p)
                    )
                })
                .collect();
            s.push_str(&format!("  singular: {}\n", parts.join(", ")));
        }
        if let Some((dev, it)) = b.exact {
            s.push_str(&format!(
                "  exact: fine-level smoothing fixed point ({it} CG iterations), {} × mean edge length from the explicit mesh\n",
                fmt_sig(dev)
            ));
        }
        if let Some(q) = b.quality {
            s.push_str(&quality_line(&q));
        }
        Ok(s.trim_end().to_string())
    }

    fn write_family(&mut self, fam: &Family, path: &syntax::StrLit) -> R<()> {
        let kind = write::family::FamilyFormat::from_path(&path.value).ok_or_else(|| {
            Fail::from(
                Diagnostic::error("blk::format", format!("a variant family is written as .csv, .json or .svg, not {:?}", path.value))
                    .label(path.span, "unknown family format")
                    .help("write B.variants \"family.csv\" (table), \".json\" (all figures) or \".svg\" (chart like the paper's Fig. 13)"),
            )
        })?;
        let target = write::resolve_path(
            &self.options.out_dir,
            &path.value,
            self.options.allow_outside_out,
        )
        .map_err(|e| path_failure(e, path))?;
        if self.options.check_only {
            return Ok(());
        }
        write::atomic_write(&target, |w| write::family::write(w, kind, fam)).map_err(|e| {
            Fail::from(
                Diagnostic::error("blk::write", format!("could not write {}: {e}", path.value))
                    .label(path.span, "write failed")
                    .help("check that the output directory is writable; nothing was left half-written"),
            )
        })?;
        self.written.push_back(PathBuf::from(&path.value));
        Ok(())
    }

    /// Format, encoding and file of a `write` statement.
    /// The patch kind of `type word` / `type cyclic("partner")`.
    fn patch_kind(&self, t: &syntax::PatchTypeExpr) -> R<crate::boundary::PatchKind> {
        use crate::boundary::PatchKind;
        let partner = t.partner.as_ref().map(|p| p.value.as_str());
        if let Some(p) = &t.partner {
            check_patch_name(&p.value, p.span)?;
            if t.word.name != "cyclic" {
                return Err(Diagnostic::error(
                    "blk::patch-type",
                    format!("only `cyclic` names a partner, not `{}`", t.word.name),
                )
                .label(p.span, "partner given here")
                .help(format!("write `type {}` alone", t.word.name))
                .into());
            }
        }
        PatchKind::from_word(&t.word.name, partner).ok_or_else(|| {
            let d = if t.word.name == "cyclic" {
                Diagnostic::error("blk::patch-type", "a cyclic patch needs its partner")
                    .label(t.word.span, "no partner")
                    .help("write type cyclic(\"outlet\") on the inlet, naming the patch it repeats")
            } else {
                let mut d = Diagnostic::error(
                    "blk::patch-type",
                    format!("unknown patch type `{}`", t.word.name),
                )
                .label(t.word.span, "not a patch type");
                d = match did_you_mean(&t.word.name, PatchKind::WORDS.iter().copied()) {
                    Some(s) => d.help(format!(
                        "did you mean `{s}`? types: {}",
                        PatchKind::WORDS.join(", ")
                    )),
                    None => d.help(format!("types: {}", PatchKind::WORDS.join(", "))),
                };
                d
            };
            Fail::from(d)
        })
    }

    /// Gives boundary name `name` a type; one name has one type.
    fn set_patch_type(&mut self, name: &str, t: &syntax::PatchTypeExpr) -> R<()> {
        let kind = self.checked_patch_type(name, t)?;
        self.record_patch_type(name, kind, t.span);
        Ok(())
    }

    /// Records a type checked by [`Self::checked_patch_type`] (and the
    /// cyclic partner's type back).
    fn record_patch_type(&mut self, name: &str, kind: crate::boundary::PatchKind, span: Span) {
        if let crate::boundary::PatchKind::Cyclic { partner } = &kind {
            if !self.boundary.kinds.contains_key(partner) {
                let back = crate::boundary::PatchKind::Cyclic {
                    partner: name.to_string(),
                };
                self.boundary.kinds.insert(partner.clone(), back);
                self.patch_type_spans.insert(partner.clone(), span);
            }
        }
        if !self.boundary.kinds.contains_key(name) {
            self.boundary.kinds.insert(name.to_string(), kind);
            self.patch_type_spans.insert(name.to_string(), span);
        }
    }

    /// The type `t` for `name`, checked against every type given so far
    /// (and the default patch's); nothing is recorded.
    fn checked_patch_type(
        &self,
        name: &str,
        t: &syntax::PatchTypeExpr,
    ) -> R<crate::boundary::PatchKind> {
        self.checked_patch_type_as(name, t, false)
    }

    /// As [`Self::checked_patch_type`]; `as_default`: for `boundary default`,
    /// which may change the type the default patch has so far.
    fn checked_patch_type_as(
        &self,
        name: &str,
        t: &syntax::PatchTypeExpr,
        as_default: bool,
    ) -> R<crate::boundary::PatchKind> {
        let kind = self.patch_kind(t)?;
        if kind == crate::boundary::PatchKind::Wedge {
            return Err(Diagnostic::error(
                "blk::patch-type",
                "`wedge` patches need an axisymmetric mesh (a few degrees of rotation), which blk does not make",
            )
            .label(t.span, "no wedge geometry")
            .help("for a 2D case use one layer with `empty` caps; for symmetry use symmetryPlane")
            .into());
        }
        let current = |n: &str| -> Option<crate::boundary::PatchKind> {
            self.boundary.kinds.get(n).cloned().or_else(|| {
                (!as_default && n == self.boundary.default.name)
                    .then(|| self.boundary.default.kind.clone())
            })
        };
        if let crate::boundary::PatchKind::Cyclic { partner } = &kind {
            if partner == name {
                return Err(Diagnostic::error(
                    "blk::patch-type",
                    format!("cyclic patch {name:?} cannot be its own partner"),
                )
                .label(t.span, "partner is itself")
                .help("name the opposite patch, e.g. type cyclic(\"outlet\") on \"inlet\"")
                .into());
            }
            if *partner == self.boundary.default.name {
                return Err(Diagnostic::error(
                    "blk::patch-type",
                    format!("{partner:?} is the default patch and cannot be the cyclic partner of {name:?}"),
                )
                .label(t.span, "partner is the default patch")
                .help("name the opposite edges or faces and give that name as the partner")
                .into());
            }
            // a cyclic pair: the partner must not pair with a third patch
            let back = crate::boundary::PatchKind::Cyclic {
                partner: name.to_string(),
            };
            match current(partner) {
                Some(k) if k != back => {
                    let mut d = Diagnostic::error(
                        "blk::patch-type",
                        format!("{partner:?} is already of type {} and cannot be the cyclic partner of {name:?}", describe_kind(&k)),
                    )
                    .label(t.span, "second partner");
                    if let Some(sp) = self.patch_type_spans.get(partner) {
                        d = d.label(*sp, "its type was given here");
                    }
                    return Err(d.help("a cyclic patch has exactly one partner, and the partner is cyclic back").into());
                }
                _ => {}
            }
        }
        match current(name) {
            Some(k) if k != kind => {
                let mut d = Diagnostic::error(
                    "blk::patch-type",
                    format!(
                        "boundary name {name:?} has type {} and cannot also be {}",
                        describe_kind(&k),
                        describe_kind(&kind)
                    ),
                )
                .label(t.span, "second type");
                if let Some(sp) = self.patch_type_spans.get(name) {
                    d = d.label(*sp, "first type given here");
                }
                Err(d
                    .help(
                        "one name is one patch with one type; use another name for the other faces",
                    )
                    .into())
            }
            _ => Ok(kind),
        }
    }

    fn write_target(
        &self,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
    ) -> R<(write::Format, write::Encoding, PathBuf)> {
        let format = write::Format::from_path(&path.value).map_err(|e| {
            Fail::from(
                Diagnostic::error("blk::format", e.to_string())
                    .label(path.span, "unknown format")
                    .help(format!(
                        "supported: {}",
                        write::Format::SUPPORTED.join(", ")
                    )),
            )
        })?;
        let encoding = match mode {
            None => write::Encoding::Default,
            Some(m) if m.name == "ascii" => write::Encoding::Ascii,
            Some(m) => match m.name.as_str() {
                "full" => write::Encoding::Full,
                _ => write::Encoding::Binary,
            }
            .checked(format)
            .map_err(|e| {
                Fail::from(
                    Diagnostic::error("blk::format", e)
                        .label(m.span, "not available for this format")
                        .help("leave the mode out for the format's default"),
                )
            })?,
        };
        let target = write::resolve_path(
            &self.options.out_dir,
            &path.value,
            self.options.allow_outside_out,
        )
        .map_err(|e| path_failure(e, path))?;
        Ok((format, encoding, target))
    }

    fn write_block(
        &mut self,
        name: &str,
        value_span: Span,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
    ) -> R<()> {
        let (format, encoding, target) = self.write_target(path, mode)?;
        if self.options.check_only {
            // still validate the block
            self.ensure_built(name, true)?;
            return Ok(());
        }
        let b = self.ensure_built(name, false)?;
        let st = &self.blocks[name_key(name)];
        write::write_block(&target, format, encoding, &st.spec, &b, &self.boundary)
            .map_err(|e| write_failure(e, path, Some(value_span)))?;
        self.written.push_back(PathBuf::from(&path.value));
        Ok(())
    }
}

impl Session {
    /// Builds a network of the named blocks; errors get the blocks' spans.
    /// Builds a network of the named blocks; errors get the blocks' spans.
    fn network(
        &mut self,
        names: &[String],
        use_span: Span,
        check_only: bool,
    ) -> R<network::Network> {
        let mut specs = Vec::with_capacity(names.len());
        for n in names {
            specs.push(
                self.blocks
                    .get(name_key(n))
                    .ok_or(Fail::Poisoned)?
                    .spec
                    .clone(),
            );
        }
        let targets = match self.network_sizes.get(&names.join(",")).cloned() {
            Some((size, span)) => Some(self.edge_targets(&specs, &size, span)?),
            None => None,
        };
        if let (Some(t), Some(ratio)) = (
            &targets,
            self.network_transitions.get(&names.join(",")).copied(),
        ) {
            network::auto_transitions(&mut specs, t, ratio);
        }
        // a network is rebuilt only when one of its blocks changed
        let key = names.join(",");
        let want_mesh = !(check_only || self.options.check_only);
        let mut resolved_specs = specs.clone();
        if let Some((cached_specs, net)) = self.network_cache.get(&key) {
            if *cached_specs == specs {
                if net.mesh.is_some() || !want_mesh {
                    return Ok((**net).clone());
                }
                // same blocks: keep the division numbers already assigned
                for (s, e) in resolved_specs.iter_mut().zip(&net.external) {
                    s.divisions = Some(e.clone());
                }
            }
        }
        let limits: Vec<Vec<network::EdgeLimit>> = names
            .iter()
            .map(|n| {
                self.blocks[name_key(n)]
                    .edge_limits
                    .iter()
                    .map(EdgeLimits::plain)
                    .collect()
            })
            .collect();
        let net = network::build_network_limited(
            &resolved_specs,
            targets.as_deref(),
            Some(&limits),
            !want_mesh,
        )
        .map_err(|e| Fail::from(self.network_diag(names, e, use_span)))?;
        self.network_cache
            .insert(key, (specs, Rc::new(net.clone())));
        Ok(net)
    }

    /// Wanted element counts on every block edge: its length over the
    /// element size at its midpoint (a number or a field of x, y).
    fn edge_targets(&mut self, specs: &[BlockSpec], size: &Value, span: Span) -> R<Vec<Vec<f64>>> {
        let mut out = Vec::with_capacity(specs.len());
        for s in specs {
            let k = s.corners.len();
            let mut t = Vec::with_capacity(k);
            for e in 0..k {
                let (a, b) = (s.corners[e], s.corners[(e + 1) % k]);
                // mean of the size at five points along the edge
                let mut h = 0.0;
                for i in 0..5 {
                    let p = a.lerp(b, (i as f64 + 0.5) / 5.0);
                    h += match size {
                        Value::Field(expr) => {
                            let expr = expr.clone();
                            self.eval_field(&expr, p)?
                        }
                        Value::Number(x) => *x,
                        _ => 1.0,
                    } / 5.0;
                }
                // a size so small that the count leaves the representable
                // division numbers would otherwise become N = 1 silently
                let want = (b - a).length() / h;
                if !(want.is_finite() && want <= 1e7) {
                    return Err(Diagnostic::error(
                        "blk::size-field",
                        format!(
                            "the element size asks for {} divisions on edge {}[{e}], more than the 10^7 an edge may have",
                            if want.is_finite() { fmt_num(want.round()) } else { "infinitely many".to_string() },
                            s.name
                        ),
                    )
                    .label(span, "element size too small for this edge")
                    .help("give a size of at least the edge length / 10^7")
                    .into());
                }
                t.push(want);
            }
            out.push(t);
        }
        Ok(out)
    }

    /// Evaluates a field expression at a point: a positive number.
    fn eval_field(&mut self, expr: &Expr, p: DVec2) -> R<f64> {
        let saved = (
            self.bindings.get("x").cloned(),
            self.bindings.get("y").cloned(),
        );
        self.bindings
            .insert("x".into(), Binding::Value(Value::Number(p.x)));
        self.bindings
            .insert("y".into(), Binding::Value(Value::Number(p.y)));
        let r = self.expr(expr);
        for (k, v) in [("x", saved.0), ("y", saved.1)] {
            match v {
                Some(v) => {
                    self.bindings.insert(Name::from(k), v);
                }
                None => {
                    self.bindings.remove(name_key(k));
                }
            }
        }
        let v = r?;
        let h = self.number(&v, expr.span)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(Diagnostic::error(
                "blk::size-field",
                format!("the element size is {} at {}; it must be positive", fmt_num(h), fmt_point(p)),
            )
            .label(expr.span, "not a positive size here")
            .help("a size field gives the wanted element length at (x, y), e.g. field(0.02 + 0.1 * y)")
            .into());
        }
        Ok(h)
    }

    fn network_member(
        &mut self,
        names: &[String],
        span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        let needs_mesh = matches!(
            field,
            "nodes" | "min_element_angle" | "max_element_angle" | "min_scaled_jacobian"
        );
        let net = if needs_mesh {
            self.with_mesh(|s| s.network(names, span, false))?
        } else {
            self.network(names, span, true)?
        };
        let num = |x: f64| Ok(Value::Number(x));
        let q = net.quality;
        match field {
            "elements" => num(net.blocking.elements() as f64),
            "nodes" => num(net.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0) as f64),
            "blocks" => num(names.len() as f64),
            "shared" => num(net.shared.len() as f64),
            "min_block_angle" => num(net.min_block_angle),
            "min_element_angle" => num(q.map(|q| q.min_element_angle_deg).unwrap_or(f64::NAN)),
            "max_element_angle" => num(q.map(|q| q.max_element_angle_deg).unwrap_or(f64::NAN)),
            "min_scaled_jacobian" => num(q.map(|q| q.min_scaled_jacobian).unwrap_or(f64::NAN)),
            "singular" => Ok(Value::List(
                net.blocking
                    .singular_vertices()
                    .iter()
                    .map(|v| Value::Point(net.positions[v.0 as usize]))
                    .collect(),
            )),
            "N" => Ok(Value::List(
                net.external
                    .iter()
                    .map(|e| Value::List(e.iter().map(|&x| Value::Number(x as f64)).collect()))
                    .collect(),
            )),
            _ => Err(no_member(
                "a network",
                field,
                field_span,
                &[
                    "elements",
                    "nodes",
                    "blocks",
                    "shared",
                    "singular",
                    "N",
                    "min_block_angle",
                    "min_element_angle",
                    "max_element_angle",
                    "min_scaled_jacobian",
                ],
            )),
        }
    }

    fn network_diag(
        &self,
        names: &[String],
        e: network::NetworkError,
        use_span: Span,
    ) -> Diagnostic {
        use network::{Link, NetworkError as E};
        let st = |b: usize| &self.blocks[name_key(&names[b])];
        let edge = |r: network::EdgeRef| format!("{}[{}]", names[r.block], r.edge);
        match e {
            E::Block { block, error } => {
                let mut d = build_diag(st(block), error);
                d.message = format!("in the network, {}", d.message);
                d.label(use_span, "network used here")
            }
            E::Unresolved { edges } => {
                let list: Vec<String> = edges.iter().map(|r| edge(*r)).collect();
                let mut d = Diagnostic::error(
                    "blk::unresolved-divisions",
                    format!("no division number reaches edges {} (one chord)", list.join(", ")),
                );
                let mut seen = vec![];
                for r in &edges {
                    if !seen.contains(&r.block) {
                        seen.push(r.block);
                        d = d.label(
                            st(r.block).def_span,
                            format!("block {} has no number on this chord", names[r.block]),
                        );
                    }
                }
                d.label(use_span, "network used here").help(
                    "give `divisions [...]` to one block on the chord, or `n = [...]` to a template block",
                )
            }
            E::ChordConflict { chain, first, second } => {
                let steps: Vec<String> = chain
                    .iter()
                    .map(|(r, l)| match l {
                        Some(Link::Shared) => format!("{} =shared=", edge(*r)),
                        Some(Link::Opposite) => format!("{} =opposite=", edge(*r)),
                        None => edge(*r),
                    })
                    .collect();
                let mut d = Diagnostic::error(
                    "blk::chord-conflict",
                    format!(
                        "two division numbers on one chord: {} has {} but {} has {}; the chord: {}",
                        edge(first.0),
                        first.1,
                        edge(second.0),
                        second.1,
                        steps.join(" ")
                    ),
                );
                let mut seen = vec![];
                for (r, _) in &chain {
                    if seen.contains(&r.block) {
                        continue;
                    }
                    seen.push(r.block);
                    let s = st(r.block);
                    let text = if r.block == first.0.block {
                        format!("{} = {} here", edge(first.0), first.1)
                    } else if r.block == second.0.block {
                        format!("{} = {} here", edge(second.0), second.1)
                    } else {
                        format!("block {} carries the chord", names[r.block])
                    };
                    d = d.label(s.divisions_span.or(s.refine_span).unwrap_or(s.def_span), text);
                }
                d.label(use_span, "network used here").help(format!(
                    "give both the same number (e.g. {}), or refine a block on the chord with a transition template",
                    first.1.min(second.1)
                ))
            }
            E::NamedInterior { named, other } => {
                let s = st(named.block);
                let span = s
                    .name_spans
                    .get(named.edge)
                    .copied()
                    .flatten()
                    .unwrap_or(s.def_span);
                Diagnostic::error(
                    "blk::interior-name",
                    format!(
                        "edge {} is named {:?} but lies inside the network: it is shared with {}",
                        edge(named),
                        s.spec.edge_names[named.edge],
                        edge(other)
                    ),
                )
                .label(span, "boundary name on an interior edge")
                .label(st(other.block).def_span, format!("block {} on the other side", names[other.block]))
                .label(use_span, "network used here")
                .help("names mark boundary patches; remove this one, or name an edge on the outer boundary")
            }
            E::EdgeMeshConflict { a, b } => Diagnostic::error(
                "blk::network-edge-mesh",
                format!("shared edge {} = {} has an edge mesh on both sides", edge(a), edge(b)),
            )
            .label(st(a.block).def_span, format!("block {}", names[a.block]))
            .label(st(b.block).def_span, format!("block {}", names[b.block]))
            .label(use_span, "network used here")
            .help("give the edge mesh on one side only; the other block uses it"),
            E::TJunction {
                edge: er,
                block,
                corner,
            } => Diagnostic::error(
                "blk::non-matching-edge",
                format!(
                    "corner {corner} of block {} lies inside edge {} of block {}: the edges do not match",
                    names[block], er.edge, names[er.block]
                ),
            )
            .label(st(er.block).def_span, format!("edge {} of {}", er.edge, names[er.block]))
            .label(st(block).def_span, format!("corner {corner} of {}", names[block]))
            .label(use_span, "network used here")
            .help("split the longer edge's block so that blocks meet corner to corner"),
            E::Overlap { a, b } => {
                Diagnostic::error("blk::overlap", format!("blocks {} and {} overlap", names[a], names[b]))
                    .label(st(a).def_span, format!("block {}", names[a]))
                    .label(st(b).def_span, format!("block {}", names[b]))
                    .label(use_span, "network used here")
                    .help("blocks of a network may touch along edges but not overlap")
            }
            E::Gap { a, b, distance } => Diagnostic::error(
                "blk::gap",
                format!(
                    "corner {} of {} and corner {} of {} are {} apart: a gap between the blocks",
                    a.1,
                    names[a.0],
                    b.1,
                    names[b.0],
                    fmt_num(distance)
                ),
            )
            .label(st(a.0).def_span, format!("block {}", names[a.0]))
            .label(st(b.0).def_span, format!("block {}", names[b.0]))
            .label(use_span, "network used here")
            .help("give shared corners exactly the same coordinates (e.g. bind them with `let`)"),
            E::Infeasible {
                templates,
                fixed,
                bounds,
                minimal,
            } => {
                let mut parts: Vec<String> = templates
                    .iter()
                    .map(|&b| {
                        let t = self.blocks[name_key(&names[b])].spec.refinement.as_ref().map(|r| r.template.name).unwrap_or("template");
                        format!("the {t} template of {}", names[b])
                    })
                    .collect();
                parts.extend(fixed.iter().map(|(e, v)| format!("{} = {v}", edge(*e))));
                parts.extend(
                    bounds
                        .iter()
                        .map(|(e, lower, v)| format!("{} {} {v}", edge(*e), if *lower { ">=" } else { "<=" })),
                );
                let mut d = Diagnostic::error(
                    "blk::interval-infeasible",
                    format!(
                        "no division numbers satisfy {}: {}",
                        if minimal { "this smallest set of conflicting constraints" } else { "these conflicting constraints" },
                        parts.join(", ")
                    ),
                );
                let mut seen = vec![];
                for &b in &templates {
                    if !seen.contains(&b) {
                        seen.push(b);
                        let st = st(b);
                        d = d.label(st.refine_span.unwrap_or(st.def_span), format!("template of {}", names[b]));
                    }
                }
                for (e, lower, v) in &bounds {
                    let lim = &self.blocks[name_key(&names[e.block])].edge_limits[e.edge];
                    let sp = if *lower { lim.min } else { lim.max }.map(|x| x.1).unwrap_or(use_span);
                    d = d.label(sp, format!("{} {} {v}", edge(*e), if *lower { ">=" } else { "<=" }));
                }
                for (e, v) in &fixed {
                    if !seen.contains(&e.block) {
                        seen.push(e.block);
                        let st = st(e.block);
                        d = d.label(st.divisions_span.unwrap_or(st.def_span), format!("{} = {v}", edge(*e)));
                    }
                }
                d.label(use_span, "network used here")
                    .help("change one of these numbers, or give a transition template another orientation")
            }
            E::TooLarge => Diagnostic::error("blk::interval-too-large", "the interval assignment is too large to solve")
                .label(use_span, "network used here")
                .help("give more division numbers explicitly"),
            E::BadSharing { edges } => {
                let list: Vec<String> = edges.iter().map(|r| edge(*r)).collect();
                let mut d = Diagnostic::error(
                    "blk::overlap",
                    format!(
                        "edges {} coincide but the blocks do not lie on opposite sides",
                        list.join(", ")
                    ),
                );
                for r in &edges {
                    d = d.label(st(r.block).def_span, format!("block {}", names[r.block]));
                }
                d.label(use_span, "network used here").help(
                    "two blocks may share an edge only from opposite sides (both counter-clockwise)",
                )
            }
        }
    }

    fn describe_user_blocking(&mut self, u: &UserBlocking, span: Span) -> R<String> {
        let p = user_build(u, span, self.options.check_only)?;
        let mut s = format!(
            "blocking: {} block vertices ({} solved), {} sub-blocks\n",
            u.vertices.len(),
            p.free,
            u.quads.len()
        );
        s.push_str(&merged_summary(
            &p.blocking,
            &p.positions,
            p.mesh.as_ref(),
            p.quality,
        ));
        Ok(s.trim_end().to_string())
    }

    fn user_blocking_member(
        &mut self,
        u: &UserBlocking,
        span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        let p = user_build(u, span, false)?;
        let num = |x: f64| Ok(Value::Number(x));
        let q = p.quality;
        match field {
            "elements" => num(p.blocking.elements() as f64),
            "nodes" => num(p.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0) as f64),
            "vertices" => Ok(Value::List(
                p.positions.iter().map(|&x| Value::Point(x)).collect(),
            )),
            "singular" => Ok(Value::List(
                p.blocking
                    .singular_vertices()
                    .iter()
                    .map(|v| Value::Point(p.positions[v.0 as usize]))
                    .collect(),
            )),
            "min_block_angle" => num(p.min_block_angle),
            "min_element_angle" => num(q.map(|q| q.min_element_angle_deg).unwrap_or(f64::NAN)),
            "max_element_angle" => num(q.map(|q| q.max_element_angle_deg).unwrap_or(f64::NAN)),
            "min_scaled_jacobian" => num(q.map(|q| q.min_scaled_jacobian).unwrap_or(f64::NAN)),
            _ => Err(no_member(
                "a blocking",
                field,
                field_span,
                &[
                    "elements",
                    "nodes",
                    "vertices",
                    "singular",
                    "min_block_angle",
                    "min_element_angle",
                    "max_element_angle",
                    "min_scaled_jacobian",
                ],
            )),
        }
    }

    fn describe_network(&mut self, names: &[String], span: Span) -> R<String> {
        let net = self.network(names, span, false)?;
        let mut s = format!("network of {} blocks: {}\n", names.len(), names.join(", "));
        for (b, name) in names.iter().enumerate() {
            let built = &net.blocks[b];
            let tmpl = if built.template.name == "regular" {
                "regular".to_string()
            } else {
                format!("{} ({})", built.template.name, built.orientation)
            };
            s.push_str(&format!(
                "  {name}: {tmpl}, N = {}, n = {}, elements {}\n",
                fmt_list(&net.external[b]),
                fmt_list(&built.internal),
                built.elements()
            ));
        }
        if let Some((size, span)) = self.network_sizes.get(&names.join(",")).cloned() {
            // target versus achieved element counts, edge by edge
            let specs: Vec<BlockSpec> = names
                .iter()
                .map(|n| self.blocks[name_key(n)].spec.clone())
                .collect();
            let targets = self.edge_targets(&specs, &size, span)?;
            let mut worst = (0.0f64, String::new(), 0.0, 0);
            let mut sum = 0.0;
            let mut count = 0;
            for (b, t) in targets.iter().enumerate() {
                for (k, &want) in t.iter().enumerate() {
                    let got = net.external[b][k];
                    let dev = (got as f64 - want).abs() / want.max(1e-300);
                    sum += dev;
                    count += 1;
                    if dev > worst.0 + 1e-12 {
                        worst = (dev, format!("{}[{k}]", names[b]), want, got);
                    }
                }
            }
            if worst.1.is_empty() {
                s.push_str("  size: every edge has exactly the element count the size asks for\n");
            } else {
                s.push_str(&format!(
                    "  size: element counts vs the size field: mean deviation {:.1}%, worst {} (wanted {}, has {})\n",
                    100.0 * sum / count.max(1) as f64,
                    worst.1,
                    fmt_fixed(worst.2, 2),
                    worst.3
                ));
            }
        }
        s.push_str(&format!(
            "  shared edges {}, sub-blocks {}, block vertices {}\n",
            net.shared.len(),
            net.blocking.sub_blocks.len(),
            net.blocking.vertices.len()
        ));
        s.push_str(&merged_summary(
            &net.blocking,
            &net.positions,
            net.mesh.as_ref(),
            net.quality,
        ));
        Ok(s.trim_end().to_string())
    }

    fn write_network(
        &mut self,
        names: &[String],
        span: Span,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
    ) -> R<()> {
        let (format, encoding, target) = self.write_target(path, mode)?;
        let net = self.network(names, span, false)?;
        if self.options.check_only {
            return Ok(());
        }
        self.write_merged(
            &names.join("+"),
            &net.blocking,
            &net.positions,
            net.mesh,
            net.quality,
            net.min_block_angle,
            (format, encoding, target),
            path,
        )
    }

    /// Writes a merged blocking (network or user blocking) through the
    /// block writers.
    #[allow(clippy::too_many_arguments)]
    fn write_merged(
        &mut self,
        name: &str,
        blocking: &crate::blocking::Blocking,
        positions: &[DVec2],
        mesh: Option<crate::mesh::Mesh>,
        quality: Option<crate::quality::Quality>,
        min_block_angle: f64,
        (format, encoding, target): (write::Format, write::Encoding, PathBuf),
        path: &syntax::StrLit,
    ) -> R<()> {
        let Some(mesh) = mesh else {
            return Err(Fail::Poisoned);
        };
        let spec = BlockSpec {
            name: name.to_string(),
            corners: vec![],
            edges: vec![],
            edge_names: mesh.boundary.iter().map(|b| b.name.clone()).collect(),
            edge_named: mesh.boundary.iter().map(|b| b.named).collect(),
            divisions: None,
            refinement: None,
        };
        let built = Built {
            template: &template::NETWORK,
            orientation: Orientation::default(),
            internal: vec![],
            external: vec![],
            blocking: blocking.clone(),
            positions: positions.to_vec(),
            min_block_angle,
            mesh: Some(mesh),
            quality,
            variants_considered: None,
            exact: None,
        };
        write::write_block(&target, format, encoding, &spec, &built, &self.boundary)
            .map_err(|e| write_failure(e, path, None))?;
        self.written.push_back(PathBuf::from(&path.value));
        Ok(())
    }
}

impl Built {
    fn internal_index(&self, field: &str) -> Option<usize> {
        self.template.params.iter().position(|p| *p == field)
    }
}

fn fmt_fixed(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

fn describe_edge_mesh(m: &EdgeMesh) -> String {
    let dist = match &m.distribution {
        Distribution::Uniform => String::new(),
        Distribution::Geometric { ratio } => format!("ratio = {}", fmt_num(*ratio)),
        Distribution::Explicit(ts) => {
            let parts: Vec<String> = ts.iter().map(|&t| fmt_num(t)).collect();
            format!("nodes = [{}]", parts.join(", "))
        }
    };
    match &m.shape {
        Shape::Line if dist.is_empty() => "uniform()".into(),
        Shape::Line => format!("line({dist})"),
        Shape::Arc { through } if dist.is_empty() => format!("arc({})", fmt_point(*through)),
        Shape::Arc { through } => format!("arc({}, {dist})", fmt_point(*through)),
        Shape::Arc3 { through } => {
            let p = format!(
                "({}, {}, {})",
                fmt_num(through.x),
                fmt_num(through.y),
                fmt_num(through.z)
            );
            if dist.is_empty() {
                format!("arc({p})")
            } else {
                format!("arc({p}, {dist})")
            }
        }
    }
}

fn type_error(expected: &str, found: &Value, span: Span, extra: &str) -> Fail {
    let label = if extra.is_empty() {
        format!("expected {expected}")
    } else {
        format!("{} {extra}", found.type_name())
    };
    Diagnostic::error(
        "blk::type",
        format!("expected {expected}, found {}", found.type_name()),
    )
    .label(span, label)
    .help(format!("this needs {expected}"))
    .into()
}

fn no_member(what: &str, field: &str, span: Span, fields: &[&str]) -> Fail {
    let mut d = Diagnostic::error("blk::member", format!("{what} has no member `{field}`"))
        .label(span, "unknown member");
    d = match did_you_mean(field, fields.iter().copied()) {
        Some(s) => d.help(format!("did you mean `{s}`?")),
        None => d.help(format!("members: {}", fields.join(", "))),
    };
    d.into()
}

fn constraint_help(op: CmpOp, l: f64, r: f64) -> String {
    match op {
        CmpOp::Eq => format!("the two sides differ by {}", fmt_num(l - r)),
        CmpOp::Le | CmpOp::Lt => format!("the left side is {} too large", fmt_num(l - r)),
        CmpOp::Ge | CmpOp::Gt => format!("the left side is {} too small", fmt_num(r - l)),
        CmpOp::Ne => "both sides are equal".into(),
    }
}

fn check_len(v: &[u32], len: Option<usize>, span: Span, what: &str) -> R<()> {
    if let Some(n) = len {
        if v.len() != n {
            return Err(Diagnostic::error(
                "blk::arity",
                format!("expected {n} {what}s, found {}", v.len()),
            )
            .label(span, format!("expected {n} numbers"))
            .help("a quad block has 4 edges: divisions [N0, N1, N2, N3]")
            .into());
        }
    }
    Ok(())
}

fn division_number(v: &Value, span: Span, what: &str) -> R<u32> {
    match v {
        Value::Number(x) => {
            if x.fract() != 0.0 || !x.is_finite() {
                Err(Diagnostic::error(
                    "blk::division",
                    format!("{what} must be a whole number, found {}", fmt_num(*x)),
                )
                .label(span, "not a whole number")
                .help(format!("use {} or {}", x.floor(), x.ceil()))
                .into())
            } else if *x < 0.0 {
                Err(Diagnostic::error(
                    "blk::division",
                    format!("{what} must not be negative, found {}", fmt_num(*x)),
                )
                .label(span, "negative")
                .help("division numbers count elements along an edge: 0, 1, 2, …")
                .into())
            } else if *x > 1e7 {
                Err(Diagnostic::error(
                    "blk::division",
                    format!("{what} {} is too large", fmt_num(*x)),
                )
                .label(span, "too large")
                .help("division numbers above 10,000,000 are refused")
                .into())
            } else {
                Ok(*x as u32)
            }
        }
        other => Err(type_error("a division number", other, span, "")),
    }
}

fn binary(op: BinOp, l: Value, r: Value, ls: Span, rs: Span, whole: Span) -> R<Value> {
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
                return Err(Diagnostic::error("blk::domain", "division by zero")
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
        _ => {
            return Err(Diagnostic::error(
                "blk::type",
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

/// Largest coordinate magnitude blk accepts for a block corner: squares of
/// lengths (areas, Jacobians, the solve's energy) stay far from overflow.
pub const MAX_COORDINATE: f64 = 1e100;
/// Smallest block size accepted, for the same reason at the other end.
pub const MIN_BLOCK_SIZE: f64 = 1e-100;

/// `blk::range` for a block `size` across at distance `far` from the origin
/// (2D and 3D corners).
fn out_of_range(size: f64, far: f64, span: Span) -> Fail {
    Diagnostic::error(
        "blk::range",
        format!(
            "the block's corners are outside the range blk computes in (coordinates up to {}, blocks at least {} across; this one is {} across, {} from the origin)",
            fmt_num(MAX_COORDINATE),
            fmt_num(MIN_BLOCK_SIZE),
            fmt_num(size),
            fmt_num(far)
        ),
    )
    .label(span, "out of range")
    .help("scale the geometry into the range (e.g. another length unit)")
    .into()
}

/// Corners must be distinct, counter-clockwise and form a convex quad.
fn check_corners(c: &[DVec2], value: &Expr) -> R<()> {
    let k = c.len();
    let arg_spans: Vec<Span> = match &value.kind {
        ExprKind::Call(call) if call.args.len() == k => {
            call.args.iter().map(|a| a.value.span).collect()
        }
        _ => vec![value.span; k],
    };
    // tolerances relative to the block's own size, on corners moved to the
    // origin and scaled to unit size (a 1e-12 or a 1e160 square is a square;
    // d² of the latter would overflow); what lies within a few ulps of the
    // coordinates' magnitude cannot be told apart either
    let dist = |a: DVec2, b: DVec2| (a.x - b.x).hypot(a.y - b.y);
    let size = (0..k)
        .flat_map(|i| (0..k).map(move |j| (i, j)))
        .map(|(i, j)| dist(c[i], c[j]))
        .fold(0.0, f64::max);
    let far = c.iter().map(|p| p.abs().max_element()).fold(0.0, f64::max);
    // squared lengths and areas must stay finite in the solve and the
    // quality measures
    if far > MAX_COORDINATE || (size > 0.0 && size < MIN_BLOCK_SIZE) {
        return Err(out_of_range(size, far, value.span));
    }
    let tol = 1e-12_f64.max(64.0 * f64::EPSILON * far / size);
    let u: Vec<DVec2> = c.iter().map(|p| (*p - c[0]) / size).collect();
    for i in 0..k {
        for j in i + 1..k {
            if size == 0.0 || dist(u[i], u[j]) <= tol {
                return Err(Diagnostic::error(
                    "blk::degenerate-block",
                    format!("corners {i} and {j} coincide"),
                )
                .label(arg_spans[i], format!("corner {i}"))
                .label(arg_spans[j], format!("corner {j} is the same point"))
                .help("a block needs distinct corners")
                .into());
            }
        }
    }
    let area = 0.5 * (0..k).map(|i| u[i].perp_dot(u[(i + 1) % k])).sum::<f64>();
    let turns: Vec<f64> = (0..k)
        .map(|i| (u[(i + 1) % k] - u[i]).perp_dot(u[(i + 2) % k] - u[(i + 1) % k]))
        .collect();
    if area.abs() <= tol || turns.iter().all(|t| t.abs() <= tol) {
        return Err(Diagnostic::error(
            "blk::degenerate-block",
            "the block's corners are collinear (zero area)",
        )
        .label(value.span, "zero area")
        .help("give corners that span an area")
        .into());
    }
    if area < 0.0 {
        return Err(
            Diagnostic::error("blk::clockwise-block", "the block's corners are clockwise")
                .label(value.span, "corners run clockwise")
                .help("list the corners counter-clockwise, e.g. reverse them: quad(c0, c3, c2, c1)")
                .into(),
        );
    }
    if let Some(i) = turns.iter().position(|&t| t <= 0.0) {
        let corner = (i + 1) % k;
        return Err(Diagnostic::error(
            "blk::degenerate-block",
            format!("the block is not convex at corner {corner}"),
        )
        .label(arg_spans[corner], "re-entrant or straight corner")
        .help("a block needs convex corners; split the region into several blocks")
        .into());
    }
    Ok(())
}

/// The paper's relations for a template, with the values where they fail.
pub fn relation_failures(def: &TemplateDef, t: &[i64]) -> Vec<String> {
    let mut out = vec![];
    if def.name == "midpoint" {
        // N_r = n_(r-1) + n_(r+1): the edge sums count every radial twice
        let k = t.len();
        if k % 2 == 1 {
            let sum: i64 = t.iter().sum();
            if sum % 2 != 0 {
                out.push(format!(
                    "the sum of all external numbers must be even, but it is {sum}"
                ));
            }
        } else {
            let even: i64 = t.iter().step_by(2).sum();
            let odd: i64 = t.iter().skip(1).step_by(2).sum();
            if even % 2 != 0 {
                out.push(format!(
                    "N0 + N2 + … (every other edge) must be even, but it is {even}"
                ));
            }
            if odd % 2 != 0 {
                out.push(format!(
                    "N1 + N3 + … (every other edge) must be even, but it is {odd}"
                ));
            }
            // k = 4m: the alternating sums telescope to zero
            // (N0 − N2 + N4 − … = (n_(k−1) + n1) − (n1 + n3) + … = 0)
            if k.is_multiple_of(4) {
                for start in [0, 1] {
                    let alt: i64 = t
                        .iter()
                        .skip(start)
                        .step_by(2)
                        .enumerate()
                        .map(|(i, &x)| if i % 2 == 0 { x } else { -x })
                        .sum();
                    if alt != 0 {
                        let names: Vec<String> = (start..k)
                            .step_by(2)
                            .enumerate()
                            .map(|(i, r)| {
                                format!(
                                    "{}N{r}",
                                    if i == 0 {
                                        ""
                                    } else if i % 2 == 0 {
                                        " + "
                                    } else {
                                        " − "
                                    }
                                )
                            })
                            .collect();
                        out.push(format!(
                            "{} must be 0 for a {k}-sided block, but it is {alt}",
                            names.concat()
                        ));
                    }
                }
            }
        }
        return out;
    }
    if t.len() != 4 {
        return out;
    }
    let (a, b, c, d) = (t[0], t[1], t[2], t[3]);
    match def.name {
        "pair" | "refine3" | "refine2" | "quadtree" => {
            if a - c != d - b {
                out.push(format!(
                    "N0 − N2 must equal N3 − N1, but N0 − N2 = {a} − {c} = {} and N3 − N1 = {d} − {b} = {}",
                    a - c,
                    d - b
                ));
            }
            let fixed = |i: usize| def.fixed.iter().any(|(j, _)| *j == i);
            let fixed_value = |i: usize| {
                def.fixed
                    .iter()
                    .find(|(j, _)| *j == i)
                    .map_or(0, |(_, v)| i64::from(*v))
            };
            // a sum of two fixed numbers is a value, not a bound
            for (what, value, terms) in [
                ("N0 − N2 = n2 + n3", a - c, [2, 3]),
                ("N1 = n1 + n5", b, [1, 5]),
                ("N2 = n0 + n4", c, [0, 4]),
            ] {
                if terms.iter().all(|&i| fixed(i)) {
                    let want = fixed_value(terms[0]) + fixed_value(terms[1]);
                    if value != want {
                        out.push(format!(
                            "{what} is {want} in {}, but it is {value}",
                            def.name
                        ));
                    }
                }
            }
            let need_gap = (!fixed(2) as i64) + (!fixed(3) as i64);
            if a - c < need_gap {
                out.push(format!(
                    "N0 − N2 = n2 + n3 must be at least {need_gap}, but it is {}",
                    a - c
                ));
            }
            let need1 = (!fixed(1) as i64) + (!fixed(5) as i64);
            if b < need1 {
                out.push(format!(
                    "N1 = n1 + n5 must be at least {need1}, but it is {b}"
                ));
            }
            let need2 = (!fixed(0) as i64) + (!fixed(4) as i64);
            if c < need2 {
                out.push(format!(
                    "N2 = n0 + n4 must be at least {need2}, but it is {c}"
                ));
            }
        }
        "pair_apart" => {
            let sum = a + b + c + d;
            if sum % 2 != 0 {
                out.push(format!("N0 + N1 + N2 + N3 must be even, but it is {sum}"));
            }
            let n2 = a - b - c + d;
            let n1 = a + b - c - d;
            let n45 = -a + b + c + d;
            if n2 < 2 {
                out.push(format!(
                    "n2 = (N0 − N1 − N2 + N3)/2 must be ≥ 1, but N0 − N1 − N2 + N3 = {n2}"
                ));
            }
            if n1 < 2 {
                out.push(format!(
                    "n1 = (N0 + N1 − N2 − N3)/2 must be ≥ 1, but N0 + N1 − N2 − N3 = {n1}"
                ));
            }
            if n45 < 4 {
                out.push(format!(
                    "n4 + n5 = (−N0 + N1 + N2 + N3)/2 must be ≥ 2, but −N0 + N1 + N2 + N3 = {n45}"
                ));
            }
            if c < 2 {
                out.push(format!("N2 = n0 + n3 must be at least 2, but it is {c}"));
            }
        }
        _ => {}
    }
    out
}

fn build_diag(st: &BlockState, e: BuildError) -> Diagnostic {
    let at = st.refine_span.unwrap_or(st.def_span);
    let name = &st.spec.name;
    match e {
        BuildError::NoDivisions => Diagnostic::error("blk::no-divisions", format!("block {name} has no division numbers"))
            .label(st.def_span, "no divisions given")
            .help("add `divisions [N0, N1, N2, N3]` or refine it with a template and `n = [...]`"),
        BuildError::PlainMismatch { external } => {
            let mut d = Diagnostic::error(
                "blk::divisions-mismatch",
                format!(
                    "block {name} has divisions {} but without a template opposite edges must match (N0 = N2, N1 = N3)",
                    fmt_list(&external)
                ),
            )
            .label(st.divisions_span.unwrap_or(st.def_span), "opposite edges differ");
            let fits: Vec<String> = template::TEMPLATES
                .iter()
                .flat_map(|t| Orientation::all(t.sides).map(move |o| (*t, o)))
                .filter(|(t, o)| t.sides == external.len() && divisions::feasible(t, &o.from_block(&external), Bounds { min: 1 }))
                .map(|(t, o)| format!("`refine {name} with {}(choose = max_min_angle, {o})`", t.name))
                .take(2)
                .collect();
            d = if fits.is_empty() {
                d.help("make opposite edges equal, or refine the block with a template")
            } else {
                d.help(format!("a transition template fits: {}", fits.join(" or ")))
            };
            d
        }
        BuildError::Mismatch { given, from_internal } => Diagnostic::error(
            "blk::divisions-mismatch",
            format!(
                "internal numbers give divisions {} but block {name} has {}",
                fmt_list(&from_internal),
                fmt_list(&given)
            ),
        )
        .label(at, "")
        .help("change n or the block's divisions"),
        BuildError::Infeasible { external } => {
            let def = st
                .spec
                .refinement
                .as_ref()
                .map(|r| r.template)
                .unwrap_or_else(|| template::midpoint(external.len()));
            let t: Vec<i64> = external.iter().map(|&x| x as i64).collect();
            let why = relation_failures(def, &t);
            let mut msg = format!("no internal numbers of `{}` fit divisions {}", def.name, fmt_list(&external));
            if !why.is_empty() {
                msg.push_str(&format!(": {}", why.join("; ")));
            }
            Diagnostic::error("blk::infeasible", msg)
                .label(st.divisions_span.unwrap_or(at), "infeasible divisions")
                .help("change the block's divisions so that the relation holds (e.g. add 1 to one edge)")
        }
        BuildError::EdgeMesh { edge, error } => Diagnostic::error("blk::edge-mesh", format!("edge {edge} of block {name}: {error}"))
            .label(at, "while meshing this block")
            .help("fix the edge mesh given with `edge B[k] = ...`"),
        BuildError::Instantiate(template::InstantiateError::MergeConflict { a, b }) => Diagnostic::error(
            "blk::zero-divisions",
            format!("zero division numbers would merge vertices {a} and {b}, which sit at different places"),
        )
        .label(at, "this template layout collapses badly")
        .help("use other zero entries, or only positive internal numbers"),
        BuildError::Instantiate(e) => Diagnostic::error("blk::template", format!("template could not be laid out: {e:?}"))
            .label(at, "")
            .help("check the internal numbers"),
        BuildError::Topology(crate::blocking::TopologyError::TooLarge { elements, cap }) => Diagnostic::error(
            "blk::too-large",
            format!("the mesh would have {elements} elements, more than the limit of {cap}"),
        )
        .label(at, "too many elements")
        .help(format!("use smaller division numbers, or run with --max-elements {elements} if the machine has the memory (about 50 bytes per element)")),
        BuildError::Topology(e) => Diagnostic::error("blk::topology", format!("inconsistent blocking: {e:?}"))
            .label(at, "")
            .help("this is a bug in the template data; please report it"),
        BuildError::Solve(_) => Diagnostic::error(
            "blk::singular-system",
            "the block-vertex equations are singular: some interior vertices are not tied to the boundary",
        )
        .label(at, "")
        .help("use positive internal division numbers"),
        BuildError::Inverted { sub_blocks } => {
            let parts: Vec<String> = sub_blocks
                .iter()
                .map(|(n, a)| format!("{n} (corner angle {}°)", fmt_fixed(*a, 1)))
                .collect();
            Diagnostic::error(
                "blk::inverted",
                format!("block {name}: sub-blocks {} are inverted or not convex", parts.join(", ")),
            )
            .label(at, "these internal numbers place block vertices badly")
            .help("choose other internal numbers (try `choose = max_min_angle`) or another orientation")
        }
        BuildError::ZeroLength { edges } => {
            let parts: Vec<String> = edges.iter().map(|(a, b)| format!("{a}–{b}")).collect();
            Diagnostic::error(
                "blk::zero-length",
                format!("block {name}: blocking edges of zero length between distinct vertices: {}", parts.join(", ")),
            )
            .label(at, "degenerate layout")
            .help("a zero-length edge needs a zero division number so that its vertices merge")
        }
        BuildError::InvertedElements { count, sub_blocks } => Diagnostic::error(
            "blk::inverted-elements",
            format!(
                "block {name}: {count} element{} would be inverted or degenerate, in sub-block{} {}",
                if count == 1 { "" } else { "s" },
                if sub_blocks.len() == 1 { "" } else { "s" },
                sub_blocks.join(", ")
            ),
        )
        .label(at, "this layout folds the mesh over")
        .help("a strongly curved or graded edge pulls elements across each other: use more divisions, milder grading or a flatter arc, or other internal numbers"),
        BuildError::Exact(msg) => Diagnostic::error("blk::exact", format!("block {name}: the exact fine-level solve failed: {msg}"))
            .label(at, "refined with `exact`")
            .help("drop `exact` to keep the explicit mesh, or use fewer divisions"),
    }
}

/// The variant family as a text table (at most `max_rows` rows).
pub fn family_table(f: &Family, max_rows: usize) -> String {
    let mut s = format!(
        "variants of {} with {} ({}), N = {}: {} variants, n_regular = {}\n",
        f.block,
        f.template,
        f.orientation,
        fmt_list(&f.external),
        f.variants.len(),
        f.n_regular
    );
    s.push_str("     #");
    for p in &f.params {
        s.push_str(&format!(" {p:>4}"));
    }
    s.push_str("  block angle  element angles      elements   size\n");
    let opt = |x: Option<f64>| {
        x.map(|v| format!("{v:.3}"))
            .unwrap_or_else(|| "invalid".into())
    };
    for (i, v) in f.variants.iter().enumerate().take(max_rows) {
        s.push_str(&format!("  {:>4}", i + 1));
        for n in &v.internal {
            s.push_str(&format!(" {n:>4}"));
        }
        let range = match (v.min_element_angle_deg, v.max_element_angle_deg) {
            (Some(a), Some(b)) => format!("{a:.3}..{b:.3}"),
            _ => "invalid".into(),
        };
        s.push_str(&format!(
            "  {:>11}  {:<18} {:>8}  {:>5.3}\n",
            opt(v.min_block_angle_deg),
            range,
            v.elements,
            v.size_ratio
        ));
    }
    if f.variants.len() > max_rows {
        s.push_str(&format!(
            "  … {} more (write {}.variants \"family.csv\" for all)\n",
            f.variants.len() - max_rows,
            f.block
        ));
    }
    let show = |label: &str, i: Option<usize>| -> String {
        match i {
            Some(i) => format!(
                "{label}: #{} n = {}, min block angle {}°\n",
                i + 1,
                fmt_list(&f.variants[i].internal),
                opt(f.variants[i].min_block_angle_deg)
            ),
            None => format!("{label}: none valid\n"),
        }
    };
    s.push_str(&show("best", f.best));
    s.push_str(&show("worst", f.worst));
    s.trim_end().to_string()
}

/// Numbers of a number, point or (nested) list, in order.
fn flatten_numbers(v: &Value) -> Option<Vec<f64>> {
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

fn shape_text(c: &[DVec2]) -> String {
    let pts: Vec<String> = c.iter().map(|&p| fmt_point(p)).collect();
    let f = if c.len() == 4 { "quad" } else { "polygon" };
    format!("{f}({})", pts.join(", "))
}

/// Four significant digits, for small relative figures.
fn fmt_sig(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e-3 {
        format!("{x:.4}")
    } else {
        format!("{x:.3e}")
    }
}

/// Builds a user blocking, mapping its errors to diagnostics at `span`.
fn user_build(u: &UserBlocking, span: Span, check_only: bool) -> R<user_blocking::PlacedBlocking> {
    use UserBlockingError as E;
    user_blocking::build_user(u, check_only).map_err(|e| {
        let (code, msg, help) = match e {
            E::BadIndex { quad, index } => (
                "blk::index",
                format!("sub-block {quad} uses vertex {index}, but there are only {} vertices", u.vertices.len()),
                "vertex indices count from 0".to_string(),
            ),
            E::RepeatedCorner { quad } => ("blk::degenerate-block", format!("sub-block {quad} uses a vertex twice"), "give four distinct vertices".into()),
            E::ZeroDims { quad } => ("blk::division", format!("sub-block {quad} has a zero division number"), "every sub-block needs at least 1 × 1 elements".into()),
            E::Clockwise { quad } => (
                "blk::clockwise-block",
                format!("sub-block {quad} is clockwise at the given vertex positions"),
                "list its vertices counter-clockwise".into(),
            ),
            E::EdgeDivisions { a, b } => (
                "blk::divisions-mismatch",
                format!(
                    "the edge shared by sub-block {} (side {}) and sub-block {} (side {}) has {} and {} divisions",
                    a.0, a.1, b.0, b.1, a.2, b.2
                ),
                "opposite sides of a sub-block share a division number; make the chord's numbers equal".into(),
            ),
            E::NonManifold { quads } => (
                "blk::overlap",
                format!("sub-blocks {quads:?} meet at one edge from the same side or more than two at once"),
                "every interior edge joins exactly two sub-blocks from opposite sides".into(),
            ),
            E::Unused { vertex } => ("blk::unused-vertex", format!("vertex {vertex} is in no sub-block"), "remove it or use it".into()),
            E::Singular => (
                "blk::singular-system",
                "the block-vertex equations are singular".to_string(),
                "fix at least the boundary vertices".into(),
            ),
            E::Inverted { quads } => (
                "blk::inverted",
                format!("sub-blocks {quads:?} come out inverted or non-convex after the solve"),
                "change division numbers or fix more vertices".into(),
            ),
            E::Topology(crate::blocking::TopologyError::TooLarge { elements, cap }) => (
                "blk::too-large",
                format!("the mesh would have {elements} elements, more than the limit of {cap}"),
                format!("use smaller dims, or run with --max-elements {elements} if the machine has the memory"),
            ),
            E::Topology(t) => ("blk::topology", format!("inconsistent blocking: {t:?}"), "check the quads".into()),
        };
        Fail::from(Diagnostic::error(code, msg).label(span, "in this blocking").help(help))
    })
}

/// Counts, singular vertices and quality of a merged blocking.
fn merged_summary(
    blocking: &crate::blocking::Blocking,
    positions: &[DVec2],
    mesh: Option<&crate::mesh::Mesh>,
    quality: Option<crate::quality::Quality>,
) -> String {
    let mut s = format!(
        "  elements {}, nodes {}\n",
        blocking.elements(),
        mesh.map(|m| m.nodes.len()).unwrap_or(0)
    );
    let val = blocking.valences();
    let sing: Vec<String> = blocking
        .singular_vertices()
        .iter()
        .map(|v| {
            format!(
                "{} ({}-valent) at {}",
                blocking.vertex(*v).name,
                val[v.0 as usize],
                fmt_point(positions[v.0 as usize])
            )
        })
        .collect();
    s.push_str(&format!(
        "  singular: {}\n",
        if sing.is_empty() {
            "none".to_string()
        } else {
            sing.join(", ")
        }
    ));
    if let Some(q) = quality {
        s.push_str(&quality_line(&q));
    }
    s
}

/// The quality line of `print`.
fn quality_line(q: &crate::quality::Quality) -> String {
    format!(
        "  quality: min block angle {}°, element angles {}°..{}°, min scaled Jacobian {}\n",
        fmt_fixed(q.min_block_angle_deg, 3),
        fmt_fixed(q.min_element_angle_deg, 3),
        fmt_fixed(q.max_element_angle_deg, 3),
        fmt_fixed(q.min_scaled_jacobian, 4)
    )
}

fn describe_kind(k: &crate::boundary::PatchKind) -> String {
    match k {
        crate::boundary::PatchKind::Cyclic { partner } => format!("cyclic({partner:?})"),
        k => k.word().to_string(),
    }
}

/// A boundary name: a word that every format carries unchanged (Gmsh,
/// Abaqus and OpenFOAM all accept letters, digits and `_`).
fn check_patch_name(name: &str, span: Span) -> R<()> {
    let ok = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        return Ok(());
    }
    Err(Diagnostic::error(
        "blk::edge-name",
        format!(
            "boundary name {name:?} must start with a letter and use only letters, digits and `_`"
        ),
    )
    .label(span, "invalid boundary name")
    .help("use a name like \"inlet\" or \"wall_top\"; every format writes it unchanged")
    .into())
}

/// A failed write as a diagnostic: boundary types the mesh or the format
/// cannot carry get their own code; anything else is an I/O failure.
fn write_failure(e: std::io::Error, path: &syntax::StrLit, value: Option<Span>) -> Fail {
    write_failure_with(
        e,
        path,
        value,
        "check that the output directory exists and is writable; nothing was left half-written",
    )
}

/// As [`write_failure`], with the help line for plain I/O failures.
fn write_failure_with(
    e: std::io::Error,
    path: &syntax::StrLit,
    value: Option<Span>,
    io_help: &str,
) -> Fail {
    use write::polymesh::PolyMeshError;
    let inner = e.get_ref();
    let help = if inner.is_some_and(|r| r.is::<write::Unsupported>()) {
        Some("write the periodic pair to …/constant/polyMesh or system/blockMeshDict, or give the names another type; nothing was written")
    } else {
        match inner.and_then(|r| r.downcast_ref::<PolyMeshError>()) {
            Some(PolyMeshError::Cyclic { .. }) => Some("a cyclic pair needs as many faces on both sides, each the translate of its partner: give both edges the same divisions and edge mesh; nothing was written"),
            Some(PolyMeshError::Empty { .. }) => Some("`empty` is for the front and back caps of a one-layer extrusion (e.g. extrude(…, layers = 1, back = \"frontAndBack\", front = \"frontAndBack\")); use symmetryPlane or patch elsewhere; nothing was written"),
            Some(PolyMeshError::Reserved { .. }) => Some("`frontAndBack` holds the two caps of a one-cell-thick 2D mesh; give the edge another name; nothing was written"),
            Some(PolyMeshError::NotPlanar { .. }) => Some("OpenFOAM needs a symmetryPlane to be flat: split it into planar names, or use type symmetry; nothing was written"),
            Some(PolyMeshError::Unlabelled { .. }) => Some("this is a bug: every boundary face should have a patch; nothing was written"),
            None => None,
        }
    };
    let mut d = if let Some(help) = help {
        Diagnostic::error(
            "blk::patch-type",
            format!("cannot write {}: {e}", path.value),
        )
        .label(path.span, "not written")
        .help(help)
    } else {
        Diagnostic::error("blk::write", format!("could not write {}: {e}", path.value))
            .label(path.span, "write failed")
            .help(io_help)
    };
    if let Some(v) = value {
        d = d.label(v, "");
    }
    Fail::from(d)
}

fn path_failure(e: write::PathError, path: &syntax::StrLit) -> Fail {
    let (label, help) = match e {
        write::PathError::Symlink(_) => (
            "through a symbolic link",
            "write to a real directory inside the output directory (remove the link), or run with --allow-outside-out",
        ),
        _ => (
            "outside the output directory",
            "give a path relative to the output directory, or run with --allow-outside-out",
        ),
    };
    Fail::from(
        Diagnostic::error("blk::path", e.to_string())
            .label(path.span, label)
            .help(help),
    )
}

fn fmt_non_finite(x: f64) -> &'static str {
    if x.is_nan() {
        "not a number (NaN)"
    } else if x > 0.0 {
        "infinite"
    } else {
        "−infinite"
    }
}
