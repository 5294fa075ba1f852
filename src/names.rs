//! Every set of words the language has, listed once: keywords, templates
//! and objectives (builtin functions are the table in `eval::builtins`,
//! next to the functions that run them; output formats are
//! `write::Format`). The parser's recovery and messages, the evaluator,
//! REPL completion and the README's tables all read these lists, and
//! `tests/names.rs` checks that the grammar and the README agree with them.

/// A reserved word of the language.
#[derive(Debug, Clone, Copy)]
pub struct Keyword {
    pub word: &'static str,
    /// Begins a statement (error recovery resumes at such a line).
    pub starts_statement: bool,
    /// The statement binds or changes the name after the keyword (`let x`,
    /// `block B`, …): a statement that fails to parse poisons that name.
    pub binds_name: bool,
    /// What it does, in a few words (editor hovers).
    pub summary: &'static str,
}

const fn statement(word: &'static str, binds_name: bool, summary: &'static str) -> Keyword {
    Keyword {
        word,
        starts_statement: true,
        binds_name,
        summary,
    }
}

const fn word(word: &'static str, summary: &'static str) -> Keyword {
    Keyword {
        word,
        starts_statement: false,
        binds_name: false,
        summary,
    }
}

/// Every keyword (the grammar's `keyword` rule lists the same words).
pub const KEYWORDS: &[Keyword] = &[
    statement("let", true, "`let x = value`: binds a name to a value"),
    statement("block", true, "`block B = quad(…) divisions [n0, n1, n2, n3]`: defines a block (2D `quad`/`polygon`, 3D `box`/`hex`/`extrude`)"),
    statement("edge", true, "`edge B[k] = graded(…)`, `edge B[k] named \"wall\" type wall`, `edge B[k] count n`: an edge's mesh, name, patch type or division goal"),
    statement("face", false, "`face H[k] named \"inlet\" type patch` or `= project(S)`: a 3D block face's name, type or projection"),
    statement("boundary", false, "`boundary [default] \"name\" type …`: the patch type of a boundary name (or the default patch)"),
    statement("refine", true, "`refine B with pair(…)`: refines a block with a template (its internal numbers given or chosen)"),
    statement("variants", true, "`variants B with pair_apart(…)`: every internal-number vector of a template for the block, with its quality"),
    statement("constrain", false, "`constrain B.N0 >= 8`: a hard relation between division numbers"),
    statement("print", false, "`print v`: shows a value (a block's divisions, counts and quality)"),
    statement("write", false, "`write B \"out.vtu\" [binary]`: writes a mesh (format from the extension)"),
    statement("for", false, "`for i in 0..n { … }`: repeats statements over a range or a list"),
    statement("fn", true, "`fn f(a, b) = expr` or `fn f(a) { … }`: a user function"),
    statement("param", true, "`param h = 0.1`: a value that `--set h=…` or `--sweep` can change"),
    statement("use", false, "`use \"lib/file.blk\"`: runs a module (relative to the script)"),
    statement("scale", false, "`scale 0.001`: written coordinates are multiplied by it"),
    word("in", "`for x in …`"),
    word("with", "`refine B with template(…)`"),
    word("divisions", "`divisions [n0, n1, …]`: the division number of each block edge"),
    word("exact", "`refine B with … exact`: exact arithmetic for the block vertices"),
    word("named", "`named \"name\"`: a boundary name for an edge or face"),
    word("count", "`edge B[k] count n`: a soft goal for an edge's division number"),
    word("type", "`type wall` (patch, wall, symmetryPlane, empty, cyclic(\"partner\"), …): a patch type"),
    word("default", "`boundary default \"walls\"`: the patch of faces without a name"),
    word("ascii", "`write … ascii`: text output"),
    word("binary", "`write … binary`: binary output"),
];

/// The words that begin a statement.
pub fn statement_keywords() -> impl Iterator<Item = &'static str> {
    KEYWORDS
        .iter()
        .filter(|k| k.starts_statement)
        .map(|k| k.word)
}

/// Whether `word` is a keyword.
pub fn is_keyword(word: &str) -> bool {
    KEYWORDS.iter().any(|k| k.word == word)
}

/// What kind of block a template refines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TemplateKind {
    /// A 4-sided block (`quad`), from `template::TEMPLATES`.
    Quad,
    /// A k-sided block (`polygon`, and quads): generated for k.
    Polygon,
    /// A neighbour's template mirrored across the shared edge.
    Mirror,
    /// A hex block (`box`, `hex`).
    Hex,
}

/// A name usable after `refine B with` / `variants B with`.
#[derive(Debug, Clone, Copy)]
pub struct TemplateName {
    pub name: &'static str,
    pub kind: TemplateKind,
    /// What it does, in a few words (docs/design.md has every picture).
    pub summary: &'static str,
}

/// Every template.
pub const TEMPLATES: &[TemplateName] = &[
    TemplateName {
        name: "pair",
        kind: TemplateKind::Quad,
        summary: "a directly connected 3-valent / 5-valent singularity pair (docs/design.md §3.3)",
    },
    TemplateName {
        name: "pair_apart",
        kind: TemplateKind::Quad,
        summary: "a pair that is not directly connected (docs/design.md §3.4)",
    },
    TemplateName {
        name: "refine3",
        kind: TemplateKind::Quad,
        summary: "`pair` with n4 = n5 = 0: 3-refinement of one corner, one 3-valent vertex (docs/design.md §3.5)",
    },
    TemplateName {
        name: "refine2",
        kind: TemplateKind::Quad,
        summary: "`pair` with n2 = n4 = n5 = 0: 2-refinement, three sub-blocks at a 3-valent vertex (docs/design.md §3.5)",
    },
    TemplateName {
        name: "quadtree",
        kind: TemplateKind::Quad,
        summary: "`pair` with n2 = n3 = 0: a structured 2×2 split, no singularity (docs/design.md §3.5)",
    },
    TemplateName {
        name: "midpoint",
        kind: TemplateKind::Polygon,
        summary: "midpoint subdivision of a k-sided block, one quad per corner (docs/design.md §3.6)",
    },
    TemplateName {
        name: "replica",
        kind: TemplateKind::Mirror,
        summary: "a neighbour's template mirrored across the shared edge (docs/design.md §3.8)",
    },
    TemplateName {
        name: "pair3d",
        kind: TemplateKind::Hex,
        summary: "the 3D template: 14 hexes, or its 2/4/8 patterns (docs/design.md §8.2)",
    },
];

/// The 2D templates (quads and polygons, `replica`), in table order.
pub fn templates_2d() -> impl Iterator<Item = &'static str> {
    TEMPLATES
        .iter()
        .filter(|t| t.kind != TemplateKind::Hex)
        .map(|t| t.name)
}

/// The templates a 4-sided block takes directly.
pub fn quad_templates() -> impl Iterator<Item = &'static str> {
    TEMPLATES
        .iter()
        .filter(|t| matches!(t.kind, TemplateKind::Quad | TemplateKind::Polygon))
        .map(|t| t.name)
}

/// What `choose = …` optimizes.
#[derive(Debug, Clone, Copy)]
pub struct ObjectiveName {
    pub name: &'static str,
    /// Chosen for 2D templates.
    pub quads: bool,
    /// Chosen for `pair3d`.
    pub hexes: bool,
    pub summary: &'static str,
}

/// Every objective of `choose`.
pub const OBJECTIVES: &[ObjectiveName] = &[
    ObjectiveName {
        name: "max_min_angle",
        quads: true,
        hexes: false,
        summary: "largest minimum sub-block corner angle (the paper's criterion; the default)",
    },
    ObjectiveName {
        name: "max_min_element_angle",
        quads: true,
        hexes: false,
        summary: "largest minimum element angle of the fine mesh",
    },
    ObjectiveName {
        name: "min_elements",
        quads: true,
        hexes: true,
        summary: "fewest elements",
    },
    ObjectiveName {
        name: "max_min_jacobian",
        quads: false,
        hexes: true,
        summary: "largest minimum scaled Jacobian of the sub-blocks (the 3D default)",
    },
];

/// The objectives of 2D templates.
pub fn objectives_2d() -> impl Iterator<Item = &'static str> {
    OBJECTIVES.iter().filter(|o| o.quads).map(|o| o.name)
}

/// The objectives of `pair3d`.
pub fn objectives_3d() -> impl Iterator<Item = &'static str> {
    OBJECTIVES.iter().filter(|o| o.hexes).map(|o| o.name)
}
