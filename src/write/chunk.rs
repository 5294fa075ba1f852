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
