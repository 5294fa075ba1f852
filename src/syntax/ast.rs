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
        name: Ident,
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
        block: Ident,
        template: Call,
        exact: bool,
    },
    Variants {
        block: Ident,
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
        /// `partitions = n`.
        partitions: Option<Expr>,
    },
    Expr(Expr),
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
