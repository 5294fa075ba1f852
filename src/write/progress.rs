//! A progress spinner for big meshes written to a terminal.

use std::io::{self, Write};
use std::path::Path;

/// Element count above which a progress bar is shown (when stderr is a terminal).
pub const PROGRESS_ELEMENTS: usize = 1_000_000;

/// Counts bytes into a progress spinner.
pub(super) struct Progress<'w> {
    pub(super) inner: &'w mut dyn Write,
    pub(super) bar: indicatif::ProgressBar,
}

impl Write for Progress<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.bar.inc(n as u64);
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

pub(super) fn progress_bar(target: &Path, elements: usize) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if elements <= PROGRESS_ELEMENTS || !io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new_spinner();
    let style =
        indicatif::ProgressStyle::with_template("{spinner} {msg} {bytes} ({bytes_per_sec})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner());
    bar.set_style(style);
    bar.set_message(format!("writing {}", target.display()));
    Some(bar)
}
