/**
 * tree-sitter grammar of the blk language (`.blk` scripts), written after
 * `grammar/blk.pest`, which is the language's definition: statements are
 * keyword-led and need no separator (`;` is a blank), `#` starts a comment,
 * and calls, members and indexes bind only without a blank before their
 * `(`, `.` or `[` (so a new line never continues an expression by
 * accident). `tests/editors.rs` parses every script in `scripts/` with it
 * and compares its highlighting with the pest parse.
 *
 * Regenerate `src/` after a change: `tree-sitter generate` in this folder.
 */

const commaSep = (rule) => optional(seq(rule, repeat(seq(",", rule)), optional(",")));

module.exports = grammar({
  name: "blk",

  extras: ($) => [/[ \t\r\n;]/, $.comment],

  word: ($) => $.identifier,

  conflicts: ($) => [
    // `write X "f"` then a name: a write option (`width = 1600`) or the
    // next statement
    [$.write_statement],
  ],

  rules: {
    source_file: ($) => repeat($._statement),

    _statement: ($) =>
      choice(
        $.let_statement,
        $.block_statement,
        $.edge_statement,
        $.face_statement,
        $.boundary_statement,
        $.refine_statement,
        $.variants_statement,
        $.constrain_statement,
        $.print_statement,
        $.write_statement,
        $.for_statement,
        $.function_definition,
        $.param_statement,
        $.use_statement,
        $.scale_statement,
        $.expression_statement,
      ),

    let_statement: ($) => seq("let", field("name", $.identifier), "=", field("value", $._expression)),

    block_statement: ($) =>
      seq("block", field("name", $.block_target), "=", field("value", $._expression),
        optional(seq("divisions", field("divisions", $._expression)))),

    // `B`, or an element of a block array: `W[i]`, `W[i][j]`
    block_target: ($) => seq($.identifier, repeat(seq(token.immediate("["), $._expression, "]"))),

    edge_statement: ($) =>
      seq("edge", $._postfix, optional(seq("=", $._expression)), optional($.edge_name), repeat($.edge_limit)),

    edge_limit: ($) => seq(choice("count", ">=", "<="), $._expression),

    edge_name: ($) => seq("named", $.string, optional($.patch_type)),

    patch_type: ($) => prec.right(seq("type", $.identifier, optional(seq("(", $.string, ")")))),

    face_statement: ($) =>
      seq("face", $._postfix, choice(seq("=", $._expression, optional($.edge_name)), $.edge_name)),

    boundary_statement: ($) => seq("boundary", optional("default"), $.string, optional($.patch_type)),

    refine_statement: ($) => seq("refine", $.block_target, "with", $.call, optional("exact")),

    variants_statement: ($) => seq("variants", $.block_target, "with", $.call),

    constrain_statement: ($) =>
      seq("constrain", $._expression, choice("==", "<=", ">=", "!=", "<", ">"), $._expression),

    print_statement: ($) => seq("print", $._expression),

    write_statement: ($) =>
      seq("write", $._expression, $.string, optional(choice("ascii", "binary", "full")),
        optional(seq($.write_option, repeat(seq(",", $.write_option))))),

    // `partitions = 8`, `width = 1600`, `colour = "quality"`: not keywords
    write_option: ($) => seq(field("name", $.identifier), "=", $._expression),

    expression_statement: ($) => $._expression,

    for_statement: ($) => seq("for", $.identifier, "in", choice($.range, $._expression), $.body),

    range: ($) => seq($._expression, choice("..=", ".."), $._expression),

    body: ($) => seq("{", repeat($._statement), "}"),

    function_definition: ($) =>
      seq("fn", field("name", $.identifier), "(", commaSep($.identifier), ")",
        choice(seq("=", $._expression), $.body)),

    param_statement: ($) => seq("param", field("name", $.identifier), "=", $._expression),

    use_statement: ($) => seq("use", $.string),

    scale_statement: ($) => seq("scale", $._expression),

    // ---- expressions ----
    _expression: ($) => choice($.binary_expression, $.unary_expression, $._postfix),

    binary_expression: ($) =>
      choice(
        prec.left(1, seq($._expression, choice("+", "-"), $._expression)),
        prec.left(2, seq($._expression, choice("*", "/"), $._expression)),
      ),

    // `-a * b` is `(-a) * b`, as in the pest grammar
    unary_expression: ($) => prec(3, seq("-", $._postfix)),

    _postfix: ($) => choice($._primary, $.member_expression, $.index_expression),

    member_expression: ($) =>
      prec(4, seq($._postfix, token.immediate("."), field("member", alias(token.immediate(/[A-Za-z_][A-Za-z0-9_]*/), $.member_name)))),

    index_expression: ($) => prec(4, seq($._postfix, token.immediate("["), $._expression, "]")),

    _primary: ($) => choice($.call, $.number, $.string, $.tuple, $.list, $.identifier),

    call: ($) =>
      seq(field("function", $.identifier), token.immediate("("), commaSep(choice($.named_argument, $._expression)), ")"),

    named_argument: ($) => seq(field("name", $.identifier), "=", $._expression),

    tuple: ($) => seq("(", $._expression, repeat(seq(",", $._expression)), optional(","), ")"),

    list: ($) => seq("[", commaSep($._expression), "]"),

    identifier: (_) => /[A-Za-z_][A-Za-z0-9_]*/,

    // `1.5`, `.5`, `2e-3`; (pest also reads `1.` — not here: `0..n` must
    // stay a range without look-ahead)
    number: (_) => /(\d+(\.\d+)?|\.\d+)([eE][+-]?\d+)?/,

    string: (_) => /"[^"\n]*"/,

    comment: (_) => token(seq("#", /[^\n]*/)),
  },
});
