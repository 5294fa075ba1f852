//! The abstract syntax tree. Every node carries its source span.

use crate::diag::Span;

#[derive(Debug, Clone, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Program {
    pub stmts: Vec<Stmt>,
    /// Statements that failed to parse: (byte offset, the name they would
    /// bind or change, when it can be told), so evaluation can silence
    /// later uses of that name instead of reporting cascades.
    pub failed: Vec<(usize, String)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CmpOp {
    Eq,
    Ne,
    Le,
    Ge,
    Lt,
    Gt,
}

impl CmpOp {
    pub fn symbol(self) -> &'static str {
        match self {
            CmpOp::Eq => "==",
            CmpOp::Ne => "!=",
            CmpOp::Le => "<=",
            CmpOp::Ge => ">=",
            CmpOp::Lt => "<",
            CmpOp::Gt => ">",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum StmtKind {
    Let {
        name: Ident,
        value: Expr,
    },
    Block {
        target: BlockTarget,
        value: Expr,
        divisions: Option<Expr>,
    },
    Edge {
        target: Expr,
        value: Option<Expr>,
        label: Option<StrLit>,
        /// `type …` after the name.
        patch_type: Option<PatchTypeExpr>,
        /// `count n` (soft goal), `>= n`, `<= n` (hard bounds).
        limits: Vec<EdgeLimitExpr>,
    },
    /// `face H[k] named "…" [type …]`.
    Face {
        target: Expr,
        /// `= project(S)` (or a surface): the face projected onto it.
        value: Option<Expr>,
        label: Option<StrLit>,
        patch_type: Option<PatchTypeExpr>,
    },
    /// `boundary [default] "name" [type …]`.
    Boundary {
        default: bool,
        name: StrLit,
        patch_type: Option<PatchTypeExpr>,
    },
    Refine {
        block: BlockTarget,
        template: Call,
        exact: bool,
    },
    Variants {
        block: BlockTarget,
        template: Call,
    },
    Constrain {
        lhs: Expr,
        op: CmpOp,
        op_span: Span,
        rhs: Expr,
    },
    Print {
        value: Expr,
    },
    Write {
        value: Expr,
        path: StrLit,
        mode: Option<Ident>,
        /// The `name = value` options: `partitions = n`, and for pictures
        /// width, labels, colour, elements.
        options: Vec<(Ident, Expr)>,
    },
    Expr(Expr),
    /// `for i in a..b { … }` or `for x in list { … }`.
    For {
        var: Ident,
        source: ForSource,
        body: Vec<Stmt>,
    },
    /// `fn f(a, b) = expr` or `fn f(a, b) { … }`.
    Fn(std::rc::Rc<FnDef>),
    /// `param h = 0.1`.
    Param {
        name: Ident,
        value: Expr,
    },
    /// `use "lib/duct.blk"`.
    Use {
        path: StrLit,
    },
    /// `scale 0.001`.
    Scale {
        value: Expr,
    },
}

/// A block named in a statement: `B`, or an element of a block array
/// (`W[i]`, `W[i][j]`) whose indices are evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockTarget {
    pub name: Ident,
    pub indices: Vec<Expr>,
    pub span: Span,
}

/// What a `for` loop runs over.
#[derive(Debug, Clone, PartialEq)]
pub enum ForSource {
    /// `a..b` (b excluded) or `a..=b`.
    Range {
        from: Expr,
        to: Expr,
        inclusive: bool,
    },
    /// The items of a list (or the blocks of a block array).
    Each(Expr),
}

/// A user function.
#[derive(Debug, Clone, PartialEq)]
pub struct FnDef {
    pub name: Ident,
    pub params: Vec<Ident>,
    pub body: FnBody,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum FnBody {
    /// `= expr`: the value.
    Expr(Expr),
    /// `{ … }`: statements; the value is the last one if it is a bare
    /// expression, else the list of blocks the call defined.
    Stmts(Vec<Stmt>),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitKind {
    Count,
    AtLeast,
    AtMost,
}

#[derive(Debug, Clone, PartialEq)]
pub struct EdgeLimitExpr {
    pub kind: LimitKind,
    pub value: Expr,
    pub span: Span,
}

/// `type word` or `type cyclic("partner")`.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchTypeExpr {
    pub word: Ident,
    pub partner: Option<StrLit>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StrLit {
    pub value: String,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Call {
    pub func: Ident,
    pub args: Vec<Arg>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Arg {
    pub name: Option<Ident>,
    pub value: Expr,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    Number(f64),
    Str(String),
    Name(String),
    Tuple(Vec<Expr>),
    List(Vec<Expr>),
    Neg(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Call(Call),
    Member(Box<Expr>, Ident),
    Index(Box<Expr>, Box<Expr>),
}
