//! The parser alone: any bytes; UTF-8 sources are parsed, nothing may
//! panic, and parsing stays linear (libFuzzer's -timeout catches blow-ups).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(source) = std::str::from_utf8(data) {
        blkmesh_fuzz_support::on_big_stack(source, |s| {
            let _ = blkmesh::syntax::parse_program(s);
        });
    }
});
