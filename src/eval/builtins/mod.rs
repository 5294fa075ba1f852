//! The builtin functions: one table (name, family, how it is written,
//! what it does, the function that runs it), used by the evaluator, the
//! did-you-mean of unknown names, REPL completion and the README's table
//! (tests/names.rs checks that the README lists each one).

use super::*;

mod blockings;
mod edges;
mod math;
mod shapes;
mod surfaces;

/// What a builtin is for (the README groups them so).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Block shapes: 2D corners and 3D hexes.
    Shape,
    /// Edge meshes: shape and node distribution of one block edge.
    Edge,
    /// Numbers.
    Math,
    /// Several blocks as one mesh, size fields, extrusion.
    Blocking,
    /// Surfaces to project edges and faces onto.
    Surface,
}

/// How a builtin runs: on evaluated arguments, or on the call itself
/// (`field` keeps its expression unevaluated).
#[derive(Clone, Copy)]
pub(in crate::eval) enum Run {
    Values(fn(&mut Session, &Args) -> R<Value>),
    Unevaluated(fn(&mut Session, &Call) -> R<Value>),
}

/// One builtin function.
#[derive(Clone, Copy)]
pub struct Builtin {
    pub name: &'static str,
    pub family: Family,
    /// How it is written, e.g. `graded(ratio)`.
    pub form: &'static str,
    /// What it gives, in a few words.
    pub summary: &'static str,
    pub(in crate::eval) run: Run,
}

macro_rules! builtin {
    ($name:literal, $family:ident, $form:literal, $summary:literal, $run:expr) => {
        Builtin {
            name: $name,
            family: Family::$family,
            form: $form,
            summary: $summary,
            run: Run::Values($run),
        }
    };
}

/// Every builtin function, in the order the README lists them.
pub static BUILTINS: &[Builtin] = &[
    builtin!(
        "quad",
        Shape,
        "quad(c0, c1, c2, c3)",
        "a 4-sided block shape, corners counter-clockwise",
        shapes::quad
    ),
    builtin!(
        "polygon",
        Shape,
        "polygon(c0, c1, …)",
        "a 3- to 32-sided block shape (for `midpoint`)",
        shapes::polygon
    ),
    builtin!(
        "uniform",
        Edge,
        "uniform()",
        "a straight edge with equal divisions",
        edges::edge_mesh
    ),
    builtin!(
        "graded",
        Edge,
        "graded(ratio), graded(first = h, last = h, expansion = e)",
        "a straight edge graded by a ratio (last / first cell), end cell sizes or a cell-to-cell factor",
        edges::edge_mesh
    ),
    builtin!(
        "bump",
        Edge,
        "bump(ratio)",
        "a straight edge fine at both ends (middle cell / end cell = ratio)",
        edges::edge_mesh
    ),
    builtin!(
        "sections",
        Edge,
        "sections([(length, cells, ratio), …])",
        "blockMesh's multi-section grading (fractions of length and cells, a ratio each)",
        edges::edge_mesh
    ),
    builtin!(
        "nodes",
        Edge,
        "nodes([0, …, 1])",
        "a straight edge with explicit node parameters",
        edges::edge_mesh
    ),
    builtin!(
        "arc",
        Edge,
        "arc(through), arc(centre = c, angle = a)",
        "a circular arc through a point or about a centre (2D or 3D)",
        edges::edge_mesh
    ),
    builtin!(
        "polyline",
        Edge,
        "polyline([p, …])",
        "straight segments through points between the corners",
        edges::edge_mesh
    ),
    builtin!(
        "spline",
        Edge,
        "spline([p, …])",
        "the C2 cubic spline through points (centripetal, nodes by arc length)",
        edges::edge_mesh
    ),
    builtin!(
        "bspline",
        Edge,
        "bspline([p, …])",
        "the clamped cubic B-spline of control points (through the corners only)",
        edges::edge_mesh
    ),
    builtin!(
        "foam_spline",
        Edge,
        "foam_spline([p, …])",
        "blockMesh's `spline` edge exactly (Catmull-Rom, blockMesh's node placement)",
        edges::edge_mesh
    ),
    builtin!(
        "foam_bspline",
        Edge,
        "foam_bspline([p, …])",
        "blockMesh's `BSpline` edge exactly (uniform B-spline, blockMesh's node placement)",
        edges::edge_mesh
    ),
    builtin!(
        "points",
        Edge,
        "points(\"file\", from = i, to = j)",
        "the points of a file (x y or x y z per row), rows from to to",
        edges::points
    ),
    builtin!(
        "project",
        Edge,
        "project(S, first = h, …), project(p, S)",
        "the straight edge projected onto surface S (any distribution); or the point of S nearest p",
        surfaces::project
    ),
    builtin!(
        "circle",
        Surface,
        "circle((x, y), r)",
        "a circle to project 2D edges onto",
        surfaces::analytic
    ),
    builtin!(
        "plane",
        Surface,
        "plane(point, normal)",
        "a plane (3D) or a line (2D points) to project onto",
        surfaces::analytic
    ),
    builtin!(
        "sphere",
        Surface,
        "sphere((x, y, z), r)",
        "a sphere to project 3D edges and faces onto",
        surfaces::analytic
    ),
    builtin!(
        "cylinder",
        Surface,
        "cylinder(point, axis, r)",
        "the infinite cylinder of radius r about the line through point along axis",
        surfaces::analytic
    ),
    builtin!(
        "surface",
        Surface,
        "surface(\"wall.stl\")",
        "the triangles of an STL file (ASCII or binary), nearest points through a BVH",
        surfaces::stl
    ),
    builtin!(
        "line",
        Edge,
        "line(ratio = r, first = h, …)",
        "a straight edge with a distribution",
        edges::edge_mesh
    ),
    builtin!("sqrt", Math, "sqrt(x)", "square root", math::unary),
    builtin!(
        "sin",
        Math,
        "sin(degrees)",
        "sine of an angle in degrees",
        math::unary
    ),
    builtin!(
        "cos",
        Math,
        "cos(degrees)",
        "cosine of an angle in degrees",
        math::unary
    ),
    builtin!(
        "tan",
        Math,
        "tan(degrees)",
        "tangent of an angle in degrees",
        math::unary
    ),
    builtin!(
        "atan2",
        Math,
        "atan2(y, x)",
        "the angle of (x, y) in degrees",
        math::atan2
    ),
    builtin!("abs", Math, "abs(x)", "absolute value", math::unary),
    builtin!(
        "min",
        Math,
        "min(a, b, …)",
        "the smallest of numbers or lists",
        math::extreme
    ),
    builtin!(
        "max",
        Math,
        "max(a, b, …)",
        "the largest of numbers or lists",
        math::extreme
    ),
    builtin!(
        "round",
        Math,
        "round(x)",
        "the nearest whole number",
        math::unary
    ),
    builtin!(
        "floor",
        Math,
        "floor(x)",
        "the whole number below",
        math::unary
    ),
    builtin!(
        "ceil",
        Math,
        "ceil(x)",
        "the whole number above",
        math::unary
    ),
    builtin!("len", Math, "len(list)", "the length of a list", math::len),
    builtin!(
        "y_plus",
        Math,
        "y_plus(target, re, length)",
        "the first-cell height for a y+ on a flat plate (Cf = 0.026 Re^(-1/7))",
        math::y_plus
    ),
    builtin!(
        "network",
        Blocking,
        "network(A, B, …, size = h, transitions = r)",
        "blocks joined into one conformal mesh",
        blockings::network
    ),
    builtin!(
        "blocking",
        Blocking,
        "blocking(vertices = […], quads = […], dims = […])",
        "a blocking given vertex by vertex",
        blockings::blocking
    ),
    Builtin {
        name: "field",
        family: Family::Blocking,
        form: "field(expression in x, y)",
        summary: "an element size that varies in space",
        run: Run::Unevaluated(blockings::field),
    },
    builtin!(
        "box",
        Shape,
        "box(p0, p1)",
        "an axis-aligned hex block from two opposite corners",
        shapes::box_shape
    ),
    builtin!(
        "hex",
        Shape,
        "hex(p0, …, p7)",
        "a hex block: bottom face counter-clockwise, then the top",
        shapes::hex_shape
    ),
    builtin!(
        "extrude",
        Blocking,
        "extrude(B, layers = n, height = h, ratio = r, back = \"…\", front = \"…\")",
        "a 2D block or network swept along z into hexes",
        blockings::extrude
    ),
];

/// The builtin called `name`.
pub fn find(name: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.name == name)
}

/// Every builtin's name, in table order.
pub fn names() -> impl Iterator<Item = &'static str> {
    BUILTINS.iter().map(|b| b.name)
}

impl Session {
    /// A call of a builtin function.
    pub(in crate::eval) fn call(&mut self, call: &Call) -> R<Value> {
        let name = call.func.name.as_str();
        if let Some(def) = self.functions.get(name).cloned() {
            return self.call_user(&def, call);
        }
        // a function whose definition failed: its calls stay quiet
        if let Some(Binding::Poisoned) = self.bindings.get(name) {
            if find(name).is_none() {
                return Err(Fail::Poisoned);
            }
        }
        match find(name).map(|b| b.run) {
            Some(Run::Unevaluated(f)) => f(self, call),
            Some(Run::Values(f)) => {
                let args = self.call_args(call)?;
                f(self, &args)
            }
            None => {
                // the arguments' own errors first, as for a known function
                self.call_args(call)?;
                if self.missing_module {
                    return Err(Fail::Poisoned);
                }
                Err(unknown_function(call))
            }
        }
    }
}

fn unknown_function(call: &Call) -> Fail {
    let name = call.func.name.as_str();
    if let Some(t) = template::find(name) {
        return Diagnostic::error(
            codes::TEMPLATE_USE,
            format!("`{}` is a refinement template, not a value", t.name),
        )
        .label(call.span, "template used as a value")
        .help(format!(
            "use it in a refine statement: `refine B with {}(...)`",
            t.name
        ))
        .into();
    }
    let mut d = Diagnostic::error(
        codes::UNKNOWN_FUNCTION,
        format!("unknown function `{name}`"),
    )
    .label(call.func.span, "no such function");
    d = match did_you_mean(name, names()) {
        Some(s) => d
            .help(format!("did you mean `{s}`?"))
            .fix_word(call.func.span, s),
        None => d.help(format!(
            "functions: {}",
            names().collect::<Vec<_>>().join(", ")
        )),
    };
    d.into()
}
