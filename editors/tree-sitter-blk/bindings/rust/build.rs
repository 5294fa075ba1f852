// Compiles the generated parser (src/parser.c, from grammar.js by
// `tree-sitter generate`) into the crate.
fn main() {
    let src = std::path::Path::new("src");
    cc::Build::new()
        .std("c11")
        .include(src)
        .flag_if_supported("-Wno-unused-parameter")
        .file(src.join("parser.c"))
        .compile("tree-sitter-blk");
    println!("cargo:rerun-if-changed=src/parser.c");
}
