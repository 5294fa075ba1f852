//! Pictures as a user asks for them: `width`, `labels`, `colour` and
//! `elements` on `.svg`, and `.png` (the same picture in pixels, the same
//! bytes on every run). Checked on the values: the SVG's size and layers,
//! each element's fill against its scaled Jacobian, the PNG's pixels.

mod common;

use blkmesh::write::svg::quality_colour;

/// Runs a script in a fresh folder; the folder and the outcome.
fn run(src: &str) -> (tempfile::TempDir, bool, String) {
    common::run_script_kept("pictures", src)
}

fn read(dir: &tempfile::TempDir, file: &str) -> String {
    std::fs::read_to_string(dir.path().join(file)).expect(file)
}

/// The `fill="#rrggbb"` of every polygon of the layer `g#id`.
fn fills(svg: &str, id: &str) -> Vec<String> {
    let Some(start) = svg.find(&format!("<g id=\"{id}\"")) else {
        return vec![];
    };
    let layer = &svg[start..start + svg[start..].find("</g>").expect("layer end")];
    layer
        .match_indices("fill=\"#")
        .map(|(i, _)| layer[i + 7..i + 13].to_string())
        .collect()
}

const SKEWED: &str = "block B = quad((0, 0), (2, 0), (2.6, 1.4), (-0.3, 1))\nrefine B with pair(n = [4, 3, 1, 4, 3, 3])\n";

#[test]
fn svg_options_change_what_is_drawn() {
    let src = format!(
        "{SKEWED}write B \"plain.svg\"\n\
         write B \"wide.svg\" width = 1600, labels = false\n\
         write B \"q.svg\" colour = \"quality\"\n\
         write B \"s.svg\" colour = \"sub_block\"\n\
         write B \"bare.svg\" elements = false\n\
         let sj = B.min_scaled_jacobian\nprint sj\n"
    );
    let (dir, ok, err) = run(&src);
    assert!(ok, "{err}");
    let plain = read(&dir, "plain.svg");
    let wide = read(&dir, "wide.svg");
    assert!(plain.contains("width=\"800.00\""), "{}", &plain[..200]);
    assert!(wide.contains("width=\"1600.00\""), "{}", &wide[..200]);
    // no division numbers or vertex names without labels; markers stay
    assert!(plain.contains("<g id=\"divisions\"") && plain.contains(">C0</text>"));
    assert!(!wide.contains("<g id=\"divisions\"") && !wide.contains(">C0</text>"));
    assert!(wide.contains("<g id=\"vertices\">") && wide.contains("fill=\"black\""));
    // quality: one fill per element, each its scaled Jacobian's colour; the
    // skewed block's elements differ, and the worst is the block's minimum
    let q = read(&dir, "q.svg");
    let quality = fills(&q, "fill");
    assert_eq!(quality.len(), 77);
    let (mut s, _session_dir) = common::session("pictures-values");
    assert!(s.run_source(SKEWED).is_empty());
    let built = s.built("B").expect("built");
    let mesh = built.mesh.as_ref().expect("mesh");
    let mut worst = f64::INFINITY;
    for (c, cell) in mesh.cells.iter().enumerate() {
        let sj = blkmesh::quality::scaled_jacobian(cell.map(|n| mesh.nodes[n as usize]));
        worst = worst.min(sj);
        let (r, g, b) = quality_colour(sj);
        assert_eq!(quality[c], format!("{r:02x}{g:02x}{b:02x}"), "element {c}");
    }
    let distinct: std::collections::BTreeSet<&String> = quality.iter().collect();
    assert!(distinct.len() > 10, "{distinct:?}");
    assert!(q.contains("colour: scaled Jacobian"));
    assert!(worst < 0.9 && worst > 0.0, "{worst}");
    // the colour scale's ends
    assert_eq!(quality_colour(0.0), (215, 48, 39));
    assert_eq!(quality_colour(-0.5), (215, 48, 39));
    assert_eq!(quality_colour(1.0), (69, 117, 180));
    // sub-blocks: the elements of a sub-block share its colour, and pair's
    // eight sub-blocks get eight colours
    let sub = fills(&read(&dir, "s.svg"), "fill");
    assert_eq!(sub.len(), 77);
    let colours: std::collections::BTreeSet<&String> = sub.iter().collect();
    assert_eq!(colours.len(), mesh.grids.len(), "{colours:?}");
    assert_eq!(mesh.grids.len(), 8);
    let of = mesh.cell_sub_block();
    for (c, colour) in sub.iter().enumerate() {
        let first = of.iter().position(|&g| g == of[c]).expect("its sub-block");
        assert_eq!(colour, &sub[first], "element {c}");
    }
    // without element lines: the mesh layer is empty and the picture says so
    let bare = read(&dir, "bare.svg");
    let mesh_layer = &bare[bare.find("<g id=\"mesh\"").expect("mesh layer")..];
    assert!(mesh_layer[..mesh_layer.find("</g>").expect("end")]
        .find("<path")
        .is_none());
    assert!(bare.contains("element lines not drawn (elements = false)"));
    let plain_mesh = &plain[plain.find("<g id=\"mesh\"").expect("mesh layer")..];
    assert!(
        plain_mesh[..plain_mesh.find("</g>").expect("end")]
            .matches('M')
            .count()
            > 100
    );
}

#[test]
fn png_is_the_picture_in_pixels_and_the_same_every_run() {
    let src = "block S = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [8, 8, 8, 8]\n\
               write S \"s.svg\" colour = \"quality\"\n\
               write S \"s.png\" colour = \"quality\"\n\
               write S \"again.png\" colour = \"quality\"\n\
               write S \"small.png\" width = 400, labels = false\n";
    let (dir, ok, err) = run(src);
    assert!(ok, "{err}");
    let png = std::fs::read(dir.path().join("s.png")).expect("png");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(
        png,
        std::fs::read(dir.path().join("again.png")).expect("again")
    );
    let pix = resvg::tiny_skia::Pixmap::decode_png(&png).expect("decodes");
    let svg = read(&dir, "s.svg");
    assert!(svg.contains(&format!(
        "width=\"{}.00\" height=\"{}.00\"",
        pix.width(),
        pix.height()
    )));
    // a uniform square: every element has scaled Jacobian 1, so the inside
    // of the mesh is the scale's blue; the margin is white
    let at = |x: u32, y: u32| {
        let p = pix.pixel(x, y).expect("inside");
        (p.red(), p.green(), p.blue())
    };
    let blue = quality_colour(1.0);
    let mut blue_pixels = 0;
    for y in 0..pix.height() {
        for x in 0..pix.width() {
            if at(x, y) == blue {
                blue_pixels += 1;
            }
        }
    }
    // the square is (800 − 100)² pixels less its lines and labels
    assert!(blue_pixels > 300_000, "{blue_pixels}");
    assert_eq!(at(5, 5), (255, 255, 255));
    // text is drawn (the built-in font): dark pixels in the legend row
    let legend_dark = (0..pix.width())
        .flat_map(|x| (pix.height() - 30..pix.height() - 10).map(move |y| (x, y)))
        .filter(|&(x, y)| {
            let (r, g, b) = at(x, y);
            u32::from(r) + u32::from(g) + u32::from(b) < 200
        })
        .count();
    assert!(legend_dark > 200, "{legend_dark}");
    let small = resvg::tiny_skia::Pixmap::decode_png(
        &std::fs::read(dir.path().join("small.png")).expect("small"),
    )
    .expect("decodes");
    // the canvas keeps room for the legend: at least 420 pixels
    assert_eq!(small.width(), 420);
}

#[test]
fn bad_picture_options_are_coded_diagnostics() {
    let block = "block S = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [2, 2, 2, 2]\n";
    let cases = [
        (
            "write S \"a.svg\" widht = 900\n",
            "blk::argument",
            "did you mean `width`?",
        ),
        (
            "write S \"a.svg\" width = 5\n",
            "blk::argument",
            "from 200 to 16000",
        ),
        (
            "write S \"a.svg\" colour = \"rainbow\"\n",
            "blk::argument",
            "\"quality\"",
        ),
        (
            "write S \"a.svg\" labels = 3\n",
            "blk::argument",
            "true or false",
        ),
        (
            "write S \"a.svg\" width = 900, width = 1000\n",
            "blk::argument",
            "given twice",
        ),
        (
            "write S \"a.vtu\" width = 900\n",
            "blk::format",
            "picture options are for .svg and .png",
        ),
        (
            "write S.variants \"f.svg\" width = 900\n",
            "blk::format",
            "chart",
        ),
        // a square at 16000 pixels would be 256 million pixels of PNG
        (
            "write S \"a.png\" width = 16000\n",
            "blk::argument",
            "give a smaller `width`",
        ),
    ];
    for (line, code, words) in cases {
        let src = if line.contains("variants") {
            "block S = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 3, 2, 5]\nvariants S with pair()\n"
                .to_string()
                + line
        } else {
            format!("{block}{line}")
        };
        let (dir, ok, err) = run(&src);
        assert!(!ok, "{src}");
        assert!(err.contains(code) && err.contains(words), "{src}\n{err}");
        assert!(err.contains("help:"), "{err}");
        // nothing written
        for f in ["a.svg", "a.vtu", "a.png"] {
            assert!(!dir.path().join(f).exists(), "{f}");
        }
        // nor a temporary file left behind
        let left: Vec<String> = std::fs::read_dir(dir.path())
            .expect("folder")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .filter(|n| n != "case.blk")
            .collect();
        assert!(left.is_empty(), "{left:?}");
    }
}
