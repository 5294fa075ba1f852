//! Boundary names and their patch types (`named … type …`, `boundary …`).

use super::*;

/// A boundary name: a word that every format carries unchanged (Gmsh,
/// Abaqus and OpenFOAM all accept letters, digits and `_`).
pub(super) fn check_patch_name(name: &str, span: Span) -> R<()> {
    let ok = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        return Ok(());
    }
    Err(Diagnostic::error(
        codes::EDGE_NAME,
        format!(
            "boundary name {name:?} must start with a letter and use only letters, digits and `_`"
        ),
    )
    .label(span, "invalid boundary name")
    .help("use a name like \"inlet\" or \"wall_top\"; every format writes it unchanged")
    .into())
}

impl Session {
    /// The patch kind of `type word` / `type cyclic("partner")`.
    pub(super) fn patch_kind(&self, t: &syntax::PatchTypeExpr) -> R<crate::boundary::PatchKind> {
        use crate::boundary::PatchKind;
        let partner = t.partner.as_ref().map(|p| p.value.as_str());
        if let Some(p) = &t.partner {
            let mapped = t.word.name == "mappedPatch" || t.word.name == "mappedWall";
            if mapped {
                if let Err(why) = crate::boundary::mapped_entries(&p.value) {
                    return Err(Diagnostic::error(
                        codes::PATCH_TYPE,
                        format!("the entries of a {} patch: {why}", t.word.name),
                    )
                    .label(p.span, "OpenFOAM entries")
                    .help("write them as in a blockMeshDict: type mappedPatch(\"sampleMode nearestCell; sampleRegion region0; samplePatch none; offset (0.05 0 0);\")")
                    .into());
                }
            } else {
                check_patch_name(&p.value, p.span)?;
            }
            if t.word.name != "cyclic" && !mapped {
                return Err(Diagnostic::error(
                    codes::PATCH_TYPE,
                    format!("only `cyclic` names a partner, not `{}`", t.word.name),
                )
                .label(p.span, "partner given here")
                .help(format!("write `type {}` alone", t.word.name))
                .into());
            }
        }
        PatchKind::from_word(&t.word.name, partner).ok_or_else(|| {
            let d = if t.word.name == "cyclic" {
                Diagnostic::error(codes::PATCH_TYPE, "a cyclic patch needs its partner")
                    .label(t.word.span, "no partner")
                    .help("write type cyclic(\"outlet\") on the inlet, naming the patch it repeats")
            } else if t.word.name.starts_with("mapped") {
                Diagnostic::error(codes::PATCH_TYPE, format!("a {} patch needs its entries", t.word.name))
                    .label(t.word.span, "no entries")
                    .help(format!("write type {}(\"sampleMode nearestCell; sampleRegion region0; samplePatch none; offset (0.05 0 0);\")", t.word.name))
            } else {
                let mut d = Diagnostic::error(
                    codes::PATCH_TYPE,
                    format!("unknown patch type `{}`", t.word.name),
                )
                .label(t.word.span, "not a patch type");
                d = match did_you_mean(&t.word.name, PatchKind::WORDS.iter().copied()) {
                    Some(s) => d
                        .help(format!(
                            "did you mean `{s}`? types: {}",
                            PatchKind::WORDS.join(", ")
                        ))
                        .fix_word(t.word.span, s),
                    None => d.help(format!("types: {}", PatchKind::WORDS.join(", "))),
                };
                d
            };
            Fail::from(d)
        })
    }

    /// Gives boundary name `name` a type; one name has one type.
    pub(super) fn set_patch_type(&mut self, name: &str, t: &syntax::PatchTypeExpr) -> R<()> {
        let kind = self.checked_patch_type(name, t)?;
        self.record_patch_type(name, kind, t.span);
        Ok(())
    }

    /// Records a type checked by [`Self::checked_patch_type`] (and the
    /// cyclic partner's type back).
    pub(super) fn record_patch_type(
        &mut self,
        name: &str,
        kind: crate::boundary::PatchKind,
        span: Span,
    ) {
        if let crate::boundary::PatchKind::Cyclic { partner } = &kind {
            if !self.boundary.kinds.contains_key(partner) {
                let back = crate::boundary::PatchKind::Cyclic {
                    partner: name.to_string(),
                };
                self.boundary.kinds.insert(partner.clone(), back);
                self.patch_type_spans.insert(partner.clone(), span);
            }
        }
        if !self.boundary.kinds.contains_key(name) {
            self.boundary.kinds.insert(name.to_string(), kind);
            self.patch_type_spans.insert(name.to_string(), span);
        }
    }

    /// The type `t` for `name`, checked against every type given so far
    /// (and the default patch's); nothing is recorded.
    pub(super) fn checked_patch_type(
        &self,
        name: &str,
        t: &syntax::PatchTypeExpr,
    ) -> R<crate::boundary::PatchKind> {
        self.checked_patch_type_as(name, t, false)
    }

    /// As [`Self::checked_patch_type`]; `as_default`: for `boundary default`,
    /// which may change the type the default patch has so far.
    pub(super) fn checked_patch_type_as(
        &self,
        name: &str,
        t: &syntax::PatchTypeExpr,
        as_default: bool,
    ) -> R<crate::boundary::PatchKind> {
        let kind = self.patch_kind(t)?;
        if kind == crate::boundary::PatchKind::Wedge {
            return Err(Diagnostic::error(
                codes::PATCH_TYPE,
                "`wedge` patches need an axisymmetric mesh (a few degrees of rotation), which blk does not make",
            )
            .label(t.span, "no wedge geometry")
            .help("for a 2D case use one layer with `empty` caps; for symmetry use symmetryPlane")
            .into());
        }
        let current = |n: &str| -> Option<crate::boundary::PatchKind> {
            self.boundary.kinds.get(n).cloned().or_else(|| {
                (!as_default && n == self.boundary.default.name)
                    .then(|| self.boundary.default.kind.clone())
            })
        };
        if let crate::boundary::PatchKind::Cyclic { partner } = &kind {
            if partner == name {
                return Err(Diagnostic::error(
                    codes::PATCH_TYPE,
                    format!("cyclic patch {name:?} cannot be its own partner"),
                )
                .label(t.span, "partner is itself")
                .help("name the opposite patch, e.g. type cyclic(\"outlet\") on \"inlet\"")
                .into());
            }
            if *partner == self.boundary.default.name {
                return Err(Diagnostic::error(
                    codes::PATCH_TYPE,
                    format!("{partner:?} is the default patch and cannot be the cyclic partner of {name:?}"),
                )
                .label(t.span, "partner is the default patch")
                .help("name the opposite edges or faces and give that name as the partner")
                .into());
            }
            // a cyclic pair: the partner must not pair with a third patch
            let back = crate::boundary::PatchKind::Cyclic {
                partner: name.to_string(),
            };
            match current(partner) {
                Some(k) if k != back => {
                    let mut d = Diagnostic::error(
                        codes::PATCH_TYPE,
                        format!("{partner:?} is already of type {} and cannot be the cyclic partner of {name:?}", describe_kind(&k)),
                    )
                    .label(t.span, "second partner");
                    if let Some(sp) = self.patch_type_spans.get(partner) {
                        d = d.label(*sp, "its type was given here");
                    }
                    return Err(d.help("a cyclic patch has exactly one partner, and the partner is cyclic back").into());
                }
                _ => {}
            }
        }
        match current(name) {
            Some(k) if k != kind => {
                let mut d = Diagnostic::error(
                    codes::PATCH_TYPE,
                    format!(
                        "boundary name {name:?} has type {} and cannot also be {}",
                        describe_kind(&k),
                        describe_kind(&kind)
                    ),
                )
                .label(t.span, "second type");
                if let Some(sp) = self.patch_type_spans.get(name) {
                    d = d.label(*sp, "first type given here");
                }
                Err(d
                    .help(
                        "one name is one patch with one type; use another name for the other faces",
                    )
                    .into())
            }
            _ => Ok(kind),
        }
    }
}
