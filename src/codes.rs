//! Every diagnostic code, once: a constant per code and the table of
//! meanings that `docs/diagnostics.md` shows (`tests/diagnostics.rs` checks
//! the document against the table, and that a fixture under
//! `scripts/errors/` produces each code).

/// A diagnostic code and what it means.
#[derive(Debug, Clone, Copy)]
pub struct Code {
    pub code: &'static str,
    pub meaning: &'static str,
}

pub const ARGUMENT: &str = "blk::argument";
pub const ARITY: &str = "blk::arity";
pub const BARE_EXPRESSION: &str = "blk::bare-expression";
pub const BLOCK_ARRAY: &str = "blk::block-array";
pub const CHORD_CONFLICT: &str = "blk::chord-conflict";
pub const CLOCKWISE_BLOCK: &str = "blk::clockwise-block";
pub const CONSTRAINT: &str = "blk::constraint";
pub const DEGENERATE_BLOCK: &str = "blk::degenerate-block";
pub const DIVISION: &str = "blk::division";
pub const DIVISIONS_MISMATCH: &str = "blk::divisions-mismatch";
pub const DOMAIN: &str = "blk::domain";
pub const EDGE: &str = "blk::edge";
pub const EDGE_BOUND: &str = "blk::edge-bound";
pub const EDGE_MESH: &str = "blk::edge-mesh";
pub const EDGE_NAME: &str = "blk::edge-name";
pub const EXACT: &str = "blk::exact";
pub const EXTRUDED_REFINE: &str = "blk::extruded-refine";
pub const EXTRUSION: &str = "blk::extrusion";
pub const FACE_NAME: &str = "blk::face-name";
pub const FORMAT: &str = "blk::format";
pub const FUNCTION: &str = "blk::function";
pub const GAP: &str = "blk::gap";
pub const IMPORT_EDGE_CONFLICT: &str = "blk::import-edge-conflict";
pub const IMPORT_ENTRY: &str = "blk::import-entry";
pub const IMPORT_EVAL: &str = "blk::import-eval";
pub const IMPORT_INCLUDE: &str = "blk::import-include";
pub const IMPORT_SYNTAX: &str = "blk::import-syntax";
pub const IMPORT_UNSUPPORTED: &str = "blk::import-unsupported";
pub const INDEX: &str = "blk::index";
pub const INFEASIBLE: &str = "blk::infeasible";
pub const INTERIOR_NAME: &str = "blk::interior-name";
pub const INTERVAL_INFEASIBLE: &str = "blk::interval-infeasible";
pub const INTERVAL_TOO_LARGE: &str = "blk::interval-too-large";
pub const INVERTED: &str = "blk::inverted";
pub const INVERTED_ELEMENTS: &str = "blk::inverted-elements";
pub const LOOP: &str = "blk::loop";
pub const MEMBER: &str = "blk::member";
pub const MODULE: &str = "blk::module";
pub const NETWORK: &str = "blk::network";
pub const NETWORK_EDGE_MESH: &str = "blk::network-edge-mesh";
pub const NO_DIVISIONS: &str = "blk::no-divisions";
pub const NON_MATCHING_EDGE: &str = "blk::non-matching-edge";
pub const NUMBER: &str = "blk::number";
pub const OVERLAP: &str = "blk::overlap";
pub const PARAM: &str = "blk::param";
pub const PARSE: &str = "blk::parse";
pub const PARTITIONS: &str = "blk::partitions";
pub const PATCH_TYPE: &str = "blk::patch-type";
pub const PATH: &str = "blk::path";
pub const POINTS_FILE: &str = "blk::points-file";
pub const PROJECTION: &str = "blk::projection";
pub const RANGE: &str = "blk::range";
pub const RECURSION: &str = "blk::recursion";
pub const REPLICA: &str = "blk::replica";
pub const SCALE: &str = "blk::scale";
pub const SINGULAR_SYSTEM: &str = "blk::singular-system";
pub const SIZE_FIELD: &str = "blk::size-field";
pub const SURFACE: &str = "blk::surface";
pub const TEMPLATE: &str = "blk::template";
pub const TEMPLATE_FIXED: &str = "blk::template-fixed";
pub const TEMPLATE_SIDES: &str = "blk::template-sides";
pub const TEMPLATE_USE: &str = "blk::template-use";
pub const TOO_DEEP: &str = "blk::too-deep";
pub const TOO_LARGE: &str = "blk::too-large";
pub const TOPOLOGY: &str = "blk::topology";
pub const TYPE: &str = "blk::type";
pub const UNKNOWN_FUNCTION: &str = "blk::unknown-function";
pub const UNKNOWN_NAME: &str = "blk::unknown-name";
pub const UNKNOWN_TEMPLATE: &str = "blk::unknown-template";
pub const UNRESOLVED_DIVISIONS: &str = "blk::unresolved-divisions";
pub const UNUSED_VERTEX: &str = "blk::unused-vertex";
pub const WRITE: &str = "blk::write";
pub const ZERO_DIVISIONS: &str = "blk::zero-divisions";
pub const ZERO_LENGTH: &str = "blk::zero-length";

/// Every code, in alphabetical order.
pub const CODES: &[Code] = &[
    Code {
        code: ARGUMENT,
        meaning: "a named argument is unknown, misspelt, of the wrong kind, or two exclude each other",
    },
    Code {
        code: ARITY,
        meaning: "a call, list or shape has the wrong number of items",
    },
    Code {
        code: BARE_EXPRESSION,
        meaning: "a value on its own line of a script does nothing (likely a typo)",
    },
    Code {
        code: BLOCK_ARRAY,
        meaning: "an element of a block array `W[i]` that is not defined, indices of different depths, or a name used both as a block and as a block array",
    },
    Code {
        code: CHORD_CONFLICT,
        meaning: "two different division numbers reach one chord of a network (the chain is shown)",
    },
    Code {
        code: CLOCKWISE_BLOCK,
        meaning: "a block's (or sub-block's) corners run clockwise",
    },
    Code {
        code: CONSTRAINT,
        meaning: "a `constrain` relation is false",
    },
    Code {
        code: DEGENERATE_BLOCK,
        meaning: "coincident or collinear corners, a non-convex corner, a box or hex without volume",
    },
    Code {
        code: DIVISION,
        meaning: "a division number is not a whole number ≥ 0 (≥ 1 on an edge), or above 10^7",
    },
    Code {
        code: DIVISIONS_MISMATCH,
        meaning: "given internal numbers give other external divisions than the block has",
    },
    Code {
        code: DOMAIN,
        meaning: "an operation outside its domain: division by zero, the root of a negative number",
    },
    Code {
        code: EDGE,
        meaning: "an edge statement that does not fit its block (a 3D arc on a 2D block, …)",
    },
    Code {
        code: EDGE_BOUND,
        meaning: "an edge's division number violates its `>= n` / `<= n` bound",
    },
    Code {
        code: EDGE_MESH,
        meaning: "an edge mesh is invalid: a non-positive ratio, node parameters not increasing from 0 to 1, an arc through a point on the chord",
    },
    Code {
        code: EDGE_NAME,
        meaning: "a boundary name that not every format can carry (letters, digits, `_`)",
    },
    Code {
        code: EXACT,
        meaning: "the exact fine-level solve failed",
    },
    Code {
        code: EXTRUDED_REFINE,
        meaning: "an extruded 3D block cannot be refined by a template",
    },
    Code {
        code: EXTRUSION,
        meaning: "an extrusion's 2D block or network could not be rebuilt with its mesh",
    },
    Code {
        code: FACE_NAME,
        meaning: "a `face` statement on something that is not a face of a 3D block, or a bad face number",
    },
    Code {
        code: FORMAT,
        meaning: "an unknown output format, or a mode (`ascii`, `binary`, `full`) the format lacks",
    },
    Code {
        code: FUNCTION,
        meaning: "a user function defined twice over a builtin or template name, with repeated parameters, or called with the wrong arguments",
    },
    Code {
        code: GAP,
        meaning: "corners of two network blocks are close but not equal: a gap",
    },
    Code {
        code: IMPORT_EDGE_CONFLICT,
        meaning: "`blk import`: two blocks of a blockMeshDict share an edge but give it different cells (divisions or grading)",
    },
    Code {
        code: IMPORT_ENTRY,
        meaning: "`blk import`: a blockMeshDict entry is missing or malformed (no vertices/blocks, a wrong count, an unknown vertex or variable, a face of no block)",
    },
    Code {
        code: IMPORT_EVAL,
        meaning: "`blk import`: a `#calc`/`#eval` expression is not plain arithmetic or cannot be evaluated",
    },
    Code {
        code: IMPORT_INCLUDE,
        meaning: "`blk import`: an `#include` is refused (absolute, leaving the case, a variable) or cannot be read",
    },
    Code {
        code: IMPORT_SYNTAX,
        meaning: "`blk import`: the dictionary is not valid OpenFOAM syntax (unclosed bracket, comment or string, a missing `;`)",
    },
    Code {
        code: IMPORT_UNSUPPORTED,
        meaning: "`blk import`: a blockMesh feature blk does not express (projection, mergePatchPairs, polyLine/spline edges, collapsed hexes, #codeStream, other patch types); as a warning, something dropped that does not change the mesh (cell zones)",
    },
    Code {
        code: INDEX,
        meaning: "an index out of range or not a whole number ≥ 0",
    },
    Code {
        code: INFEASIBLE,
        meaning: "no internal numbers of the template fit the block's divisions (the failing relation, fitting templates and the nearest feasible divisions are shown)",
    },
    Code {
        code: INTERIOR_NAME,
        meaning: "a boundary name on an edge inside a network",
    },
    Code {
        code: INTERVAL_INFEASIBLE,
        meaning: "the interval assignment of a network has no solution (the smallest conflicting set is shown)",
    },
    Code {
        code: INTERVAL_TOO_LARGE,
        meaning: "the interval assignment ran out of search nodes",
    },
    Code {
        code: INVERTED,
        meaning: "sub-blocks come out inverted or non-convex after the block-vertex solve",
    },
    Code {
        code: INVERTED_ELEMENTS,
        meaning: "fine elements would be inverted or degenerate (strong curvature or grading)",
    },
    Code {
        code: LOOP,
        meaning: "a `for` loop over something that is not a range of whole numbers or a list, or with more than 10,000 iterations",
    },
    Code {
        code: MEMBER,
        meaning: "a value has no such member (`B.x`), or the member cannot be given yet",
    },
    Code {
        code: MODULE,
        meaning: "a `use`d module that cannot be read, is outside the project folder, uses itself (a cycle), or is not at the top level",
    },
    Code {
        code: NETWORK,
        meaning: "a network is given the same block twice, mixes 2D and 3D blocks, or meets a template face it cannot share (a `pair3d` face at corner 0, a cap of a swept 2D template, a 2- or 4-part pattern, a graded edge on an 8-part pattern, sub-block faces off the shared grid)",
    },
    Code {
        code: NETWORK_EDGE_MESH,
        meaning: "a shared edge has different edge meshes on its two sides",
    },
    Code {
        code: NO_DIVISIONS,
        meaning: "divisions are needed (to choose internal numbers, for `variants`, for a 3D block) but none were given",
    },
    Code {
        code: NON_MATCHING_EDGE,
        meaning: "a corner of one block lies inside another block's edge (a T-junction)",
    },
    Code {
        code: NUMBER,
        meaning: "an expression is not a finite number",
    },
    Code {
        code: OVERLAP,
        meaning: "network blocks or blocking sub-blocks overlap, or meet from the same side",
    },
    Code {
        code: PARAM,
        meaning: "a `param` not at the top level, given twice, or a `--set`/`--sweep` value that names no param or does not parse",
    },
    Code {
        code: PARSE,
        meaning: "the text is not a statement of the language",
    },
    Code {
        code: PARTITIONS,
        meaning: "`partitions = n` is not a whole number from 1 to the cell count, the format or target has no partitioned form, or a cyclic pair would be split",
    },
    Code {
        code: PATCH_TYPE,
        meaning: "an unknown or conflicting patch type, a cyclic pair that does not match, a type the mesh or format cannot carry",
    },
    Code {
        code: PATH,
        meaning: "a write path outside the output directory or through a symbolic link",
    },
    Code {
        code: POINTS_FILE,
        meaning: "`points(\"file\")`: a point file that cannot be read (missing, not a regular file, larger than 16 MiB, not text), a line that is not a row of 2 or 3 numbers (with its line number), or a row index out of range",
    },
    Code {
        code: PROJECTION,
        meaning: "`project`: a corner off the surface it is projected onto, a chord through a sphere's centre or a cylinder's axis, a face projected that is not a boundary face, a 2D surface on a 3D block or the reverse",
    },
    Code {
        code: RANGE,
        meaning: "block corners outside the coordinate range blk computes in",
    },
    Code {
        code: RECURSION,
        meaning: "user function calls nest deeper than 64 (a function that calls itself never ends: the language has no conditions)",
    },
    Code {
        code: REPLICA,
        meaning: "`replica(A)` of a block without a template, not a neighbour, or of another kind",
    },
    Code {
        code: SCALE,
        meaning: "a `scale` that is not a positive finite number, or given twice",
    },
    Code {
        code: SINGULAR_SYSTEM,
        meaning: "the block-vertex equations are singular (vertices not tied to the boundary)",
    },
    Code {
        code: SIZE_FIELD,
        meaning: "a size field is not positive, or asks for more than 10^7 divisions on an edge",
    },
    Code {
        code: SURFACE,
        meaning: "a surface that cannot be made: a radius that is not positive, a zero normal or axis, an STL file that cannot be read or has no triangles",
    },
    Code {
        code: TEMPLATE,
        meaning: "a template could not be laid out",
    },
    Code {
        code: TEMPLATE_FIXED,
        meaning: "`n` contradicts a template's fixed internal numbers",
    },
    Code {
        code: TEMPLATE_SIDES,
        meaning: "a template used on a block with the wrong number of sides",
    },
    Code {
        code: TEMPLATE_USE,
        meaning: "a template used as a value",
    },
    Code {
        code: TOO_DEEP,
        meaning: "brackets nested deeper than 10,000 levels",
    },
    Code {
        code: TOO_LARGE,
        meaning: "the mesh would exceed the element cap (`--max-elements`)",
    },
    Code {
        code: TOPOLOGY,
        meaning: "an inconsistent blocking (a bug in template data, or a user blocking refused late)",
    },
    Code {
        code: TYPE,
        meaning: "a value of the wrong type",
    },
    Code {
        code: UNKNOWN_FUNCTION,
        meaning: "no such function",
    },
    Code {
        code: UNKNOWN_NAME,
        meaning: "no such name",
    },
    Code {
        code: UNKNOWN_TEMPLATE,
        meaning: "no such template",
    },
    Code {
        code: UNRESOLVED_DIVISIONS,
        meaning: "no division number reaches a chord of a network",
    },
    Code {
        code: UNUSED_VERTEX,
        meaning: "a blocking vertex is in no sub-block",
    },
    Code {
        code: WRITE,
        meaning: "a file could not be written (nothing is left half-written)",
    },
    Code {
        code: ZERO_DIVISIONS,
        meaning: "zero internal numbers would merge vertices at different places",
    },
    Code {
        code: ZERO_LENGTH,
        meaning: "a blocking edge of zero length between distinct vertices",
    },
];
