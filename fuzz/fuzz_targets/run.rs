//! Parse, evaluate and write as `blk run` does, into a scratch directory.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(source) = std::str::from_utf8(data) {
        blkmesh_fuzz_support::evaluate(source, false);
    }
});
