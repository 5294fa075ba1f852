//! `write`: the file's format and encoding, and writing blocks, networks, blockings and variant families.

use super::*;

/// The help line of a plain I/O failure of a write.
pub(super) const WRITE_HELP: &str =
    "check that the output directory exists and is writable; nothing was left half-written";

/// A blocking merged from several blocks (a network) or given vertex by
/// vertex, with its fine mesh and quality.
pub(super) struct Merged<'a> {
    pub name: &'a str,
    pub blocking: &'a crate::blocking::Blocking,
    pub positions: &'a [DVec2],
    pub mesh: Option<&'a crate::mesh::Mesh>,
    pub quality: Option<crate::quality::Quality>,
}

/// Where and how a `write` statement writes.
pub(super) struct WriteTarget {
    pub format: write::Format,
    pub encoding: write::Encoding,
    pub file: PathBuf,
    /// `partitions = n`, with the span of `n`.
    pub partitions: Option<(usize, Span)>,
    pub picture: write::PictureOptions,
}

/// The `name = value` options of a `write` statement, evaluated.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct WriteOptions {
    /// `partitions = n`, with the span of `n`.
    pub partitions: Option<(usize, Span)>,
    /// Picture options, with the span of the first one given.
    pub picture: Option<(write::PictureOptions, Span)>,
}

/// The options `write` takes after the file (and mode).
pub(super) const WRITE_OPTIONS: &[&str] = &[
    "partitions",
    "width",
    "labels",
    "colour",
    "color",
    "elements",
];

impl Session {
    /// Evaluates a `write` statement's options.
    pub(super) fn write_options(&mut self, options: &[(syntax::Ident, Expr)]) -> R<WriteOptions> {
        let mut out = WriteOptions::default();
        let mut seen: Vec<&str> = Vec::new();
        let mut pic = write::PictureOptions::default();
        let mut first: Option<Span> = None;
        for (name, e) in options {
            let key = if name.name == "color" {
                "colour"
            } else {
                name.name.as_str()
            };
            if !WRITE_OPTIONS.contains(&key) {
                let mut d = Diagnostic::error(
                    codes::ARGUMENT,
                    format!("`write` has no option `{}`", name.name),
                )
                .label(name.span, "unknown option");
                d = match crate::diag::did_you_mean(&name.name, WRITE_OPTIONS.iter().copied()) {
                    Some(s) => d
                        .help(format!("did you mean `{s}`?"))
                        .fix_word(name.span, s),
                    None => d.help(format!("`write` takes {}", WRITE_OPTIONS.join(", "))),
                };
                return Err(d.into());
            }
            if seen.contains(&key) {
                return Err(Diagnostic::error(
                    codes::ARGUMENT,
                    format!("`{}` is given twice", name.name),
                )
                .label(name.span, "again")
                .help("give each option once")
                .into());
            }
            seen.push(key);
            let v = self.expr(e)?;
            if key == "partitions" {
                out.partitions = Some((partition_count(&v, e.span)?, e.span));
                continue;
            }
            first.get_or_insert(name.span.join(e.span));
            let wrong = |want: &str| -> Fail {
                Diagnostic::error(
                    codes::ARGUMENT,
                    format!("`{}` takes {want}, found {}", name.name, show_briefly(&v)),
                )
                .label(e.span, "not allowed here")
                .help(format!("write e.g. `{}`", example_of(key)))
                .into()
            };
            match (key, &v) {
                ("width", Value::Number(x))
                    if x.fract() == 0.0
                        && (write::svg::WIDTH_RANGE.0..=write::svg::WIDTH_RANGE.1).contains(x) =>
                {
                    pic.width = *x
                }
                ("width", _) => {
                    return Err(wrong(&format!(
                        "a whole number of pixels from {} to {}",
                        write::svg::WIDTH_RANGE.0,
                        write::svg::WIDTH_RANGE.1
                    )))
                }
                ("labels" | "elements", Value::Number(x)) if *x == 0.0 || *x == 1.0 => {
                    if key == "labels" {
                        pic.labels = *x == 1.0;
                    } else {
                        pic.elements = Some(*x == 1.0);
                    }
                }
                ("labels" | "elements", _) => return Err(wrong("true or false")),
                ("colour", Value::Str(s)) => match write::svg::Colour::from_word(s) {
                    Some(c) => pic.colour = c,
                    None => {
                        return Err(wrong(&format!(
                            "one of {}",
                            write::svg::Colour::WORDS
                                .iter()
                                .map(|w| format!("\"{w}\""))
                                .collect::<Vec<_>>()
                                .join(", ")
                        )))
                    }
                },
                _ => return Err(wrong("a word in quotes")),
            }
        }
        out.picture = first.map(|sp| (pic, sp));
        Ok(out)
    }
}

/// A value in a few words, for a wrong option.
fn show_briefly(v: &Value) -> String {
    match v {
        Value::Number(x) => fmt_num(*x),
        Value::Str(s) => format!("{s:?}"),
        other => other.type_name().to_string(),
    }
}

fn example_of(option: &str) -> &'static str {
    match option {
        "width" => "width = 1600",
        "labels" => "labels = false",
        "elements" => "elements = true",
        "colour" => "colour = \"quality\"",
        _ => "partitions = 4",
    }
}

/// The `n` of `partitions = n`: a whole number from 1 on (whether the
/// mesh has that many cells is known only once it is built).
pub(super) fn partition_count(v: &Value, span: Span) -> R<usize> {
    let refuse = |what: String, label: &str| -> Fail {
        Diagnostic::error(codes::PARTITIONS, what)
            .label(span, label)
            .help("write `partitions = n` with n from 1 to the number of cells, e.g. `partitions = 4`")
            .into()
    };
    match v {
        Value::Number(x) if x.is_finite() && x.fract() == 0.0 && *x >= 1.0 && *x <= 1e7 => {
            Ok(*x as usize)
        }
        Value::Number(x) if x.is_finite() && x.fract() == 0.0 && *x < 1.0 => Err(refuse(
            format!("a mesh cannot be cut into {} partitions", fmt_num(*x)),
            "at least 1",
        )),
        Value::Number(x) => Err(refuse(
            format!(
                "partitions must be a whole number from 1 to 10,000,000, found {}",
                fmt_num(*x)
            ),
            "not a partition count",
        )),
        other => Err(refuse(
            format!("partitions must be a number, found {}", other.type_name()),
            "not a number",
        )),
    }
}

/// A [`write::PartitionError`] as a diagnostic at the `n` of
/// `partitions = n` (and the file name).
pub(super) fn partition_failure(
    e: &write::polymesh::PartitionError,
    path: &syntax::StrLit,
    at: Span,
) -> Fail {
    use write::polymesh::PartitionError as P;
    let help = match e {
        P::Zero | P::TooMany { .. } => "write `partitions = n` with n from 1 to the number of cells; nothing was written".to_string(),
        P::CyclicSplit { .. } => "a cyclic pair must stay within one partition: use fewer partitions, or give the pair another type; nothing was written".to_string(),
        P::Format { .. } => format!(
            "partitions are written for {} (a polyMesh with processor directories) and .vtu (a .pvtu with pieces); nothing was written",
            "…/constant/polyMesh"
        ),
        P::Layout { .. } => "write to \"CASE/constant/polyMesh\"; the processor directories go into CASE; nothing was written".to_string(),
    };
    Fail::from(
        Diagnostic::error(
            codes::PARTITIONS,
            format!("cannot write {}: {e}", path.value),
        )
        .label(at, "partitions")
        .label(path.span, "not written")
        .help(help),
    )
}

/// What one `write` of a mesh wrote: the line printed after it, and a
/// row of a `--sweep` summary.
#[derive(Debug, Clone)]
pub struct WriteRecord {
    /// As written in the script.
    pub path: String,
    pub nodes: usize,
    pub cells: usize,
    /// `quads` or `hexes`.
    pub cell_kind: &'static str,
    /// The bytes on disk (every file of a polyMesh folder).
    pub bytes: u64,
    /// 2D: the element angle extremes (degrees) and the smallest scaled
    /// Jacobian, when the mesh has its quality.
    pub min_angle: Option<f64>,
    pub max_angle: Option<f64>,
    pub min_scaled_jacobian: Option<f64>,
}

impl WriteRecord {
    fn of(view: &write::MeshView, path: &str, file: &std::path::Path) -> WriteRecord {
        let quality = match &view.cells {
            write::view::Cells::Quads(q) => q.quality,
            write::view::Cells::Hexes(_) => None,
        };
        WriteRecord {
            path: path.to_string(),
            nodes: view.point_count(),
            cells: view.cell_count(),
            cell_kind: match view.kind() {
                write::view::CellKind::Quad => "quads",
                write::view::CellKind::Hex => "hexes",
            },
            bytes: bytes_on_disk(file),
            min_angle: quality.map(|q| q.min_element_angle_deg),
            max_angle: quality.map(|q| q.max_element_angle_deg),
            min_scaled_jacobian: quality.map(|q| q.min_scaled_jacobian),
        }
    }

    /// `wrote out/mesh.msh (1,002,001 nodes, 1,000,000 quads, 69.1 MB)`.
    pub fn line(&self) -> String {
        format!(
            "wrote {} ({} nodes, {} {}, {})",
            self.path,
            crate::fmt::thousands(self.nodes as u64),
            crate::fmt::thousands(self.cells as u64),
            if self.cells == 1 {
                &self.cell_kind
                    [..self.cell_kind.len() - if self.cell_kind == "hexes" { 2 } else { 1 }]
            } else {
                self.cell_kind
            },
            fmt_bytes(self.bytes)
        )
    }
}

/// The size of a file, or of every file under a folder.
fn bytes_on_disk(path: &std::path::Path) -> u64 {
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => std::fs::read_dir(path)
            .map(|d| d.flatten().map(|e| bytes_on_disk(&e.path())).sum::<u64>())
            .unwrap_or(0),
        Ok(m) => m.len(),
        Err(_) => 0,
    }
}

/// 512 B, 161 kB, 69.1 MB, 1.2 GB (powers of 1000, as `ls -h --si`).
pub fn fmt_bytes(n: u64) -> String {
    let x = n as f64;
    if n < 1000 {
        format!("{n} B")
    } else if x < 1e6 {
        format!("{:.0} kB", x / 1e3)
    } else if x < 1e9 {
        format!("{:.1} MB", x / 1e6)
    } else {
        format!("{:.1} GB", x / 1e9)
    }
}

impl Session {
    pub(super) fn write_family(&mut self, fam: &Family, path: &syntax::StrLit) -> R<()> {
        let kind = write::family::FamilyFormat::from_path(&path.value).ok_or_else(|| {
            Fail::from(
                Diagnostic::error(codes::FORMAT, format!("a variant family is written as .csv, .json or .svg, not {:?}", path.value))
                    .label(path.span, "unknown family format")
                    .help("write B.variants \"family.csv\" (table), \".json\" (all figures) or \".svg\" (chart like the paper's Fig. 13)"),
            )
        })?;
        let target = write::resolve_path(
            &self.options.out_dir,
            &path.value,
            self.options.allow_outside_out,
        )
        .map_err(|e| path_failure(e, path))?;
        if self.options.check_only {
            return Ok(());
        }
        write::atomic_write(&target, |w| write::family::write(w, kind, fam)).map_err(|e| {
            Fail::from(
                Diagnostic::error(codes::WRITE, format!("could not write {}: {e}", path.value))
                    .label(path.span, "write failed")
                    .help("check that the output directory is writable; nothing was left half-written"),
            )
        })?;
        self.written.push_back(PathBuf::from(&path.value));
        Ok(())
    }

    /// Format, encoding, file and partitions of a `write` statement.
    pub(super) fn write_target(
        &self,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
        options: WriteOptions,
    ) -> R<WriteTarget> {
        let partitions = options.partitions;
        let format = write::Format::from_path(&path.value).map_err(|e| {
            Fail::from(
                Diagnostic::error(codes::FORMAT, e.to_string())
                    .label(path.span, "unknown format")
                    .help(format!(
                        "supported: {}",
                        write::Format::supported().collect::<Vec<_>>().join(", ")
                    )),
            )
        })?;
        let encoding = match mode {
            None => write::Encoding::Default,
            Some(m) if m.name == "ascii" => write::Encoding::Ascii,
            Some(m) => match m.name.as_str() {
                "full" => write::Encoding::Full,
                _ => write::Encoding::Binary,
            }
            .checked(format)
            .map_err(|e| {
                Fail::from(
                    Diagnostic::error(codes::FORMAT, e)
                        .label(m.span, "not available for this format")
                        .help("leave the mode out for the format's default"),
                )
            })?,
        };
        let target = write::resolve_path(
            &self.options.out_dir,
            &path.value,
            self.options.allow_outside_out,
        )
        .map_err(|e| path_failure(e, path))?;
        if let Some((_, at)) = partitions {
            if !write::Format::has_partitions(format) {
                let e = write::polymesh::PartitionError::Format {
                    format: format.name().to_string(),
                };
                return Err(partition_failure(&e, path, at));
            }
            if format == write::Format::PolyMesh && write::polymesh::case_of(&target).is_none() {
                let e = write::polymesh::PartitionError::Layout {
                    path: path.value.clone(),
                };
                return Err(partition_failure(&e, path, at));
            }
        }
        let picture = match options.picture {
            Some((_, at)) if !format.is_picture() => {
                return Err(Diagnostic::error(
                    codes::FORMAT,
                    format!(
                        "picture options are for .svg and .png pictures, not for {}",
                        format.name()
                    ),
                )
                .label(at, "a picture option")
                .label(path.span, "not a picture")
                .help("write the picture to \"….svg\" or \"….png\", or leave the options out")
                .into());
            }
            Some((p, _)) => p,
            None => write::PictureOptions::default(),
        };
        Ok(WriteTarget {
            format,
            encoding,
            file: target,
            partitions,
            picture,
        })
    }

    /// Writes a view to a target, and reports the partitions when there
    /// are any.
    pub(super) fn write_view_to(
        &mut self,
        t: &WriteTarget,
        view: &write::MeshView,
        path: &syntax::StrLit,
        value: Option<Span>,
        io_help: &str,
    ) -> R<()> {
        // `scale x`: the file gets the coordinates times x (a copy of the
        // mesh; the session's own stays as the script gave it)
        let (quads, quad_points, hexes, hex_points);
        let scaled;
        let view = match (self.scale.map(|s| s.0).filter(|s| *s != 1.0), &view.cells) {
            (Some(k), write::view::Cells::Quads(q)) => {
                let mut m = q.mesh.clone();
                m.nodes.iter_mut().for_each(|p| *p *= k);
                quads = m;
                quad_points = q.positions.iter().map(|p| *p * k).collect::<Vec<_>>();
                let mut v = view.clone();
                if let write::view::Cells::Quads(q) = &mut v.cells {
                    q.mesh = &quads;
                    q.positions = &quad_points;
                    for g in &mut q.grading {
                        g.length *= k;
                        g.first *= k;
                        g.last *= k;
                    }
                }
                scaled = v;
                &scaled
            }
            (Some(k), write::view::Cells::Hexes(h)) => {
                let mut m = h.mesh.clone();
                m.nodes.iter_mut().for_each(|p| *p *= k);
                m.surfaces = m.surfaces.iter().map(|s| s.scaled(k)).collect();
                hexes = m;
                hex_points = h.positions.iter().map(|p| *p * k).collect::<Vec<_>>();
                let mut v = view.clone();
                if let write::view::Cells::Hexes(h) = &mut v.cells {
                    h.mesh = &hexes;
                    h.positions = &hex_points;
                }
                scaled = v;
                &scaled
            }
            _ => view,
        };
        let mut pictured;
        let view = if t.picture != write::PictureOptions::default() {
            pictured = view.clone();
            pictured.picture = t.picture;
            &pictured
        } else {
            view
        };
        let report = write::write_view_partitioned(
            &t.file,
            t.format,
            t.encoding,
            view,
            t.partitions.map(|p| p.0),
        )
        .map_err(|e| {
            if let Some(big) = e.get_ref().and_then(|r| r.downcast_ref::<write::png::TooLarge>()) {
                return Fail::from(
                    Diagnostic::error(codes::ARGUMENT, format!("cannot write {}: {big}", path.value))
                        .label(path.span, "too many pixels")
                        .help(format!(
                            "give a smaller `width` (this one makes {} pixels across); nothing was written",
                            big.width
                        )),
                );
            }
            match (
                e.get_ref()
                    .and_then(|r| r.downcast_ref::<write::polymesh::PartitionError>()),
                t.partitions,
            ) {
                (Some(pe), Some((_, at))) => partition_failure(pe, path, at),
                _ => write_failure_with(e, path, value, io_help),
            }
        })?;
        let record = WriteRecord::of(view, &path.value, &t.file);
        self.emit(&record.line());
        if let Some(r) = report {
            self.emit(&format!("wrote {}: {r}", path.value));
        }
        self.writes.push_back(record);
        self.written.push_back(PathBuf::from(&path.value));
        Ok(())
    }

    pub(super) fn write_block(
        &mut self,
        name: &str,
        value_span: Span,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
        options: WriteOptions,
    ) -> R<()> {
        let t = self.write_target(path, mode, options)?;
        if self.options.check_only {
            // still validate the block
            self.ensure_built(name, true)?;
            return Ok(());
        }
        let b = self.ensure_built(name, false)?;
        let st = &self.blocks[name_key(name)];
        let spec = st.spec.clone();
        let mesh = b.mesh.as_ref().ok_or_else(|| {
            write_failure(
                std::io::Error::other("the block has no mesh"),
                path,
                Some(value_span),
            )
        })?;
        let boundary = self.boundary.clone();
        let view = write::MeshView::block(&spec, &b, mesh, &boundary);
        self.write_view_to(&t, &view, path, Some(value_span), WRITE_HELP)
    }

    pub(super) fn write_network(
        &mut self,
        names: &[String],
        span: Span,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
        options: WriteOptions,
    ) -> R<()> {
        let t = self.write_target(path, mode, options)?;
        let net = self.network(names, span, false)?;
        if self.options.check_only {
            return Ok(());
        }
        let name = names.join("+");
        let merged = Merged {
            name: &name,
            blocking: &net.blocking,
            positions: &net.positions,
            mesh: net.mesh.as_ref(),
            quality: net.quality,
        };
        self.write_merged(merged, &t, path)
    }

    /// Writes a merged blocking (network or user blocking): a view of its
    /// mesh, with its quality, for the one writer of each format.
    pub(super) fn write_merged(
        &mut self,
        merged: Merged,
        t: &WriteTarget,
        path: &syntax::StrLit,
    ) -> R<()> {
        let Some(mesh) = merged.mesh else {
            return Err(Fail::Poisoned);
        };
        let boundary = self.boundary.clone();
        let mut view = write::MeshView::quads(
            merged.name,
            mesh,
            merged.blocking,
            merged.positions,
            &boundary,
        );
        if let write::view::Cells::Quads(q) = &mut view.cells {
            q.quality = merged.quality;
        }
        self.write_view_to(t, &view, path, None, WRITE_HELP)
    }
}
