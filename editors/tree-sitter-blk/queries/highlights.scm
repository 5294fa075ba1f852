; Highlights of blk scripts, the same classes as the TextMate grammar
; (editors/vscode) and the page's editor: keywords, numbers, strings,
; called functions, members after `.`, comments.

(comment) @comment
(string) @string
(number) @number

[
  "let" "block" "edge" "face" "boundary" "refine" "variants" "constrain"
  "print" "write" "for" "fn" "param" "use" "scale"
] @keyword

[
  "with" "divisions" "exact" "named" "count" "type" "default" "in"
  "ascii" "binary" "full"
] @keyword

(call function: (identifier) @function)
(function_definition name: (identifier) @function)
(patch_type (identifier) @function "(")
(member_expression member: (member_name) @property)
(named_argument name: (identifier) @variable.parameter)
(write_option name: (identifier) @variable.parameter)

[ "=" "==" "!=" "<" ">" "<=" ">=" "+" "-" "*" "/" ".." "..=" ] @operator
[ "(" ")" "[" "]" "{" "}" ] @punctuation.bracket
"," @punctuation.delimiter

(identifier) @variable
