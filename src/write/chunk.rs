//! Binary records gathered into large chunks before they reach the file.

use std::io::{self, Write};

/// Size of the chunks binary writers assemble before one `write_all`: at
/// least the `BufWriter` capacity of `atomic_write`, so a full chunk goes
/// straight to the file without a second copy.
pub(crate) const CHUNK: usize = 1 << 20;
/// Room for one record beyond a full chunk.
const CHUNK_SLACK: usize = 256;

/// Collects small binary records into `CHUNK`-sized blocks, so big arrays
/// cost one dynamic `write_all` per chunk instead of one per number.
pub(crate) struct Chunked<'w> {
    w: &'w mut dyn Write,
    buf: Vec<u8>,
}

impl<'w> Chunked<'w> {
    pub(crate) fn new(w: &'w mut dyn Write) -> Self {
        Chunked {
            w,
            buf: Vec::with_capacity(CHUNK + CHUNK_SLACK),
        }
    }
    /// Appends one record (small, at most a few dozen bytes); a chunk is
    /// passed on once it holds at least `CHUNK` bytes.
    /// (A fixed-size record, so the copy is inlined, not a memcpy call.)
    #[inline(always)]
    pub(crate) fn put<const N: usize>(&mut self, bytes: &[u8; N]) -> io::Result<()> {
        self.buf.extend_from_slice(bytes);
        if self.buf.len() >= CHUNK {
            self.flush_chunk()?;
        }
        Ok(())
    }
    /// Appends a record of any length (a cell of 4 or 8 ids).
    #[inline]
    pub(crate) fn put_slice(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.buf.extend_from_slice(bytes);
        if self.buf.len() >= CHUNK {
            self.flush_chunk()?;
        }
        Ok(())
    }
    /// Appends the decimal digits of `x` and then `end` (a space, `)` or a
    /// newline): the text `{x}{end}`.
    #[inline]
    pub(crate) fn put_label(&mut self, x: u64, end: u8) -> io::Result<()> {
        push_label(&mut self.buf, x, end);
        if self.buf.len() >= CHUNK {
            self.flush_chunk()?;
        }
        Ok(())
    }
    #[cold]
    #[inline(never)]
    fn flush_chunk(&mut self) -> io::Result<()> {
        self.w.write_all(&self.buf)?;
        self.buf.clear();
        Ok(())
    }
    /// Writes what is left; the inner writer is then free again.
    pub(crate) fn finish(mut self) -> io::Result<()> {
        self.w.write_all(&self.buf)?;
        self.buf.clear();
        Ok(())
    }
}

/// Two decimal digits of 0..100, in order.
const DIGIT_PAIRS: &[u8; 200] = b"\
0001020304050607080910111213141516171819\
2021222324252627282930313233343536373839\
4041424344454647484950515253545556575859\
6061626364656667686970717273747576777879\
8081828384858687888990919293949596979899";

/// Appends `{x}{end}`. The digits are written into a fixed 24-byte slot
/// and the whole slot appended, then the vector cut back to the text: a
/// copy of known size is a few stores, where appending a slice of each
/// number's own length was a `memcpy` call per number (a fifth of an
/// ASCII polyMesh's time).
#[inline]
pub(crate) fn push_label(out: &mut Vec<u8>, mut x: u64, end: u8) {
    let mut slot = [0u8; 24];
    let n = x.checked_ilog10().map_or(1, |d| d as usize + 1);
    slot[n] = end;
    let mut i = n;
    while x >= 100 {
        let r = 2 * (x % 100) as usize;
        x /= 100;
        i -= 2;
        slot[i] = DIGIT_PAIRS[r];
        slot[i + 1] = DIGIT_PAIRS[r + 1];
    }
    if x >= 10 {
        let r = 2 * x as usize;
        slot[0] = DIGIT_PAIRS[r];
        slot[1] = DIGIT_PAIRS[r + 1];
    } else {
        slot[0] = b'0' + x as u8;
    }
    let len = out.len();
    out.extend_from_slice(&slot);
    out.truncate(len + n + 1);
}

#[cfg(test)]
mod tests {
    use super::push_label;

    /// The same text as `format!("{x}{end}")` for every number of digits.
    #[test]
    fn labels_are_their_decimal_text() {
        let mut xs: Vec<u64> = vec![0, 1, 9, 10, 99, 100, 101, 999, 1000, u64::MAX, u64::MAX - 1];
        let mut p = 1u64;
        while let Some(q) = p.checked_mul(10) {
            xs.extend([p - 1, p, p + 1, q - 1]);
            p = q;
        }
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..100_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            xs.push(state >> (state % 64));
        }
        let mut out = b"x".to_vec();
        let mut expected = "x".to_string();
        for (k, &x) in xs.iter().enumerate() {
            let end = [b' ', b')', b'\n'][k % 3];
            push_label(&mut out, x, end);
            expected.push_str(&format!("{x}{}", end as char));
        }
        assert_eq!(String::from_utf8(out).unwrap(), expected);
    }
}
