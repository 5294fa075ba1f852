//! A multiply-rotate hash (Fx, as rustc uses) for the maps that match
//! millions of mesh faces or label them: SipHash dominated those runs, and
//! the keys (node ids, cell and face numbers) come from our own meshes,
//! not from an adversary. Nothing iterates these maps into an output, so
//! the written bytes do not depend on the hash.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// A `HashMap` with [`FastHasher`].
pub type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FastHasher>>;

/// The Fx hash: each word rotated into the state and multiplied.
#[derive(Default, Clone, Copy)]
pub struct FastHasher(u64);

impl FastHasher {
    #[inline]
    fn mix(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Hasher for FastHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut w = [0u8; 8];
            w.copy_from_slice(c);
            self.mix(u64::from_le_bytes(w));
        }
        let rest = chunks.remainder();
        if !rest.is_empty() {
            let mut w = [0u8; 8];
            w[..rest.len()].copy_from_slice(rest);
            self.mix(u64::from_le_bytes(w));
        }
    }
    #[inline]
    fn write_u8(&mut self, x: u8) {
        self.mix(u64::from(x));
    }
    #[inline]
    fn write_u32(&mut self, x: u32) {
        self.mix(u64::from(x));
    }
    #[inline]
    fn write_u64(&mut self, x: u64) {
        self.mix(x);
    }
    #[inline]
    fn write_usize(&mut self, x: usize) {
        self.mix(x as u64);
    }
    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fast_map_finds_what_it_holds() {
        let mut m: FastMap<(u32, u8), usize> = FastMap::default();
        for c in 0..10_000u32 {
            for f in 0..6u8 {
                m.insert((c, f), c as usize * 6 + f as usize);
            }
        }
        assert_eq!(m.len(), 60_000);
        assert_eq!(m.get(&(1234, 5)), Some(&(1234 * 6 + 5)));
        assert_eq!(m.get(&(10_000, 0)), None);
    }
}
