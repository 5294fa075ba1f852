//! `write`: the file's format and encoding, and writing blocks, networks, blockings and variant families.

use super::*;

/// A blocking merged from several blocks (a network) or given vertex by
/// vertex, with its fine mesh and quality.
pub(super) struct Merged<'a> {
    pub name: &'a str,
    pub blocking: &'a crate::blocking::Blocking,
    pub positions: &'a [DVec2],
    pub mesh: Option<&'a crate::mesh::Mesh>,
    pub quality: Option<crate::quality::Quality>,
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

    /// Format, encoding and file of a `write` statement.
    pub(super) fn write_target(
        &self,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
    ) -> R<(write::Format, write::Encoding, PathBuf)> {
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
        Ok((format, encoding, target))
    }

    pub(super) fn write_block(
        &mut self,
        name: &str,
        value_span: Span,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
    ) -> R<()> {
        let (format, encoding, target) = self.write_target(path, mode)?;
        if self.options.check_only {
            // still validate the block
            self.ensure_built(name, true)?;
            return Ok(());
        }
        let b = self.ensure_built(name, false)?;
        let st = &self.blocks[name_key(name)];
        write::write_block(&target, format, encoding, &st.spec, &b, &self.boundary)
            .map_err(|e| write_failure(e, path, Some(value_span)))?;
        self.written.push_back(PathBuf::from(&path.value));
        Ok(())
    }

    pub(super) fn write_network(
        &mut self,
        names: &[String],
        span: Span,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
    ) -> R<()> {
        let (format, encoding, target) = self.write_target(path, mode)?;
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
        self.write_merged(merged, (format, encoding, target), path)
    }

    /// Writes a merged blocking (network or user blocking): a view of its
    /// mesh, with its quality, for the one writer of each format.
    pub(super) fn write_merged(
        &mut self,
        merged: Merged,
        (format, encoding, target): (write::Format, write::Encoding, PathBuf),
        path: &syntax::StrLit,
    ) -> R<()> {
        let Some(mesh) = merged.mesh else {
            return Err(Fail::Poisoned);
        };
        let mut view = write::MeshView::quads(
            merged.name,
            mesh,
            merged.blocking,
            merged.positions,
            &self.boundary,
        );
        if let write::view::Cells::Quads(q) = &mut view.cells {
            q.quality = merged.quality;
        }
        write::write_view(&target, format, encoding, &view)
            .map_err(|e| write_failure(e, path, None))?;
        self.written.push_back(PathBuf::from(&path.value));
        Ok(())
    }
}
