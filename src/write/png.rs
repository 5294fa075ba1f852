//! A PNG of the 2D picture: the SVG the `.svg` writer makes, rendered by
//! `resvg` with one font built into the binary (DejaVu Sans,
//! `assets/fonts/`), so the pixels — and the file's bytes — are the same
//! on every machine whatever fonts it has.

use super::MeshView;
use resvg::{tiny_skia, usvg};
use std::io::{self, Write};
use std::sync::Arc;

/// The most pixels a PNG may have (200 MB of RGBA while it is drawn):
/// `width = 16000` on a square block would ask for 256 million.
pub const MAX_PIXELS: u64 = 50_000_000;

/// A PNG of more than [`MAX_PIXELS`] pixels was asked for.
#[derive(Debug)]
pub struct TooLarge {
    pub width: u32,
    pub height: u32,
}

impl std::fmt::Display for TooLarge {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "a picture of {} × {} pixels is more than a PNG may have ({} million)",
            self.width,
            self.height,
            MAX_PIXELS / 1_000_000
        )
    }
}

impl std::error::Error for TooLarge {}

/// The font every label is drawn in.
const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Writes the picture of `v` (see [`super::svg::write_svg`]) as a PNG.
pub fn write_png(w: &mut dyn Write, v: &MeshView, full: bool) -> io::Result<()> {
    let mut svg = Vec::new();
    super::svg::write_svg(&mut svg, v, full)?;
    w.write_all(&render(&svg)?)
}

/// The PNG of an SVG document.
pub fn render(svg: &[u8]) -> io::Result<Vec<u8>> {
    let fonts = usvg::FontdbResolver::new(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(FONT.to_vec());
        // every family the picture names, and the generic ones, is this one
        db.set_sans_serif_family("DejaVu Sans");
        Arc::new(db)
    });
    let resolvers = usvg::Resolvers {
        font: &fonts,
        ..Default::default()
    };
    let options = usvg::Options {
        font_family: "DejaVu Sans".to_string(),
        ..Default::default()
    };
    let tree = usvg::Tree::from_data(svg, &options, &resolvers)
        .map_err(|e| io::Error::other(format!("the picture could not be read back: {e}")))?;
    let size = tree.size().to_int_size();
    let pixels = u64::from(size.width()) * u64::from(size.height());
    if pixels > MAX_PIXELS {
        return Err(io::Error::other(TooLarge {
            width: size.width(),
            height: size.height(),
        }));
    }
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height()).ok_or_else(|| {
        io::Error::other(format!(
            "a picture of {} × {} pixels is too large",
            size.width(),
            size.height()
        ))
    })?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap
        .encode_png()
        .map_err(|e| io::Error::other(format!("PNG encoding failed: {e}")))
}
