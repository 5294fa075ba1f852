//! Boundary patches: the names and types that solvers see on the boundary.
//!
//! A name is one group in every format: all boundary edges (2D) or faces
//! (3D) that carry it form one patch, whatever block they come from. The
//! patch type belongs to the name (`edge B[k] named "wall" type wall`), so
//! one name with two types is an error in the language, never a guess here.
//! Boundary that nobody named goes to one default patch (`walls`, type
//! `wall`, settable with `boundary default "…" type …`). No patch
//! without faces is ever listed.

use crate::mesh::Mesh;
use std::collections::{BTreeMap, HashMap};

/// The type of a boundary patch, with OpenFOAM's names (also written to
/// Gmsh and Abaqus as part of the group's description).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum PatchKind {
    Patch,
    Wall,
    Symmetry,
    SymmetryPlane,
    Empty,
    Wedge,
    /// An overset (Chimera) boundary: OpenFOAM's overset solvers
    /// interpolate across it; the mesh needs nothing more.
    Overset,
    /// Periodic with the patch of the given name (faces matched by a
    /// translation).
    Cyclic {
        partner: String,
    },
    /// OpenFOAM's `mappedPatch` (or `mappedWall` with `wall`): values are
    /// sampled from elsewhere (an inlet fed from a plane downstream, a
    /// region coupling). `entries` are its dictionary entries
    /// (`sampleMode nearestCell; offset (0 0.1 0); …`), checked by
    /// [`mapped_entries`] and written as given.
    Mapped {
        wall: bool,
        entries: String,
    },
}

/// The entries of a mapped patch, one `key value…` per `;`, checked so
/// that they cannot break the file they are written into: keys are words
/// and not the ones blk writes (`type`, `nFaces`, …), values hold no
/// braces, quotes, comments, `#`, `$` or `/`, their parentheses balance,
/// and `sampleMode` is there (OpenFOAM needs it). Returns them trimmed,
/// or what is wrong.
pub fn mapped_entries(text: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    for raw in text.split(';') {
        let e = raw.split_whitespace().collect::<Vec<_>>().join(" ");
        if e.is_empty() {
            continue;
        }
        let key = e.split(' ').next().unwrap_or_default();
        let word = key.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !word {
            return Err(format!("`{key}` is not an entry name"));
        }
        if e.split_once(' ').is_none() {
            return Err(format!("the entry `{key}` has no value"));
        }
        if e.contains(['{', '}', '"', '\\', '#', '$', '/']) {
            return Err(format!(
                "the entry `{e}` holds braces, quotes, comments, `#`, `$` or `/`"
            ));
        }
        let mut depth = 0i32;
        for c in e.chars() {
            depth += match c {
                '(' => 1,
                ')' => -1,
                _ => 0,
            };
            if depth < 0 {
                break;
            }
        }
        if depth != 0 {
            return Err(format!("the parentheses of `{e}` do not balance"));
        }
        // what the writers put there themselves
        if [
            "type",
            "faces",
            "nFaces",
            "startFace",
            "inGroups",
            "physicalType",
            "neighbourPatch",
        ]
        .contains(&key)
        {
            return Err(format!("`{key}` is written by blk itself"));
        }
        out.push(e);
    }
    if !out.iter().any(|e| e.starts_with("sampleMode ")) {
        return Err("a mapped patch needs `sampleMode` (nearestCell, nearestPatchFace, …)".into());
    }
    Ok(out)
}

impl PatchKind {
    /// The words of the language (`type WORD`), in OpenFOAM's spelling.
    pub const WORDS: [&'static str; 10] = [
        "patch",
        "wall",
        "symmetry",
        "symmetryPlane",
        "empty",
        "wedge",
        "overset",
        "cyclic",
        "mappedPatch",
        "mappedWall",
    ];

    /// A kind from its word; `cyclic` needs its partner patch's name, a
    /// mapped patch its entries (checked by the caller).
    pub fn from_word(word: &str, partner: Option<&str>) -> Option<PatchKind> {
        Some(match word {
            "patch" => PatchKind::Patch,
            "wall" => PatchKind::Wall,
            "symmetry" => PatchKind::Symmetry,
            "symmetryPlane" => PatchKind::SymmetryPlane,
            "empty" => PatchKind::Empty,
            "wedge" => PatchKind::Wedge,
            "overset" => PatchKind::Overset,
            "cyclic" => PatchKind::Cyclic {
                partner: partner?.to_string(),
            },
            "mappedPatch" | "mappedWall" => PatchKind::Mapped {
                wall: word == "mappedWall",
                entries: mapped_entries(partner?).ok()?.join("; ") + ";",
            },
            _ => return None,
        })
    }

    /// OpenFOAM's `type` word.
    pub fn word(&self) -> &'static str {
        match self {
            PatchKind::Patch => "patch",
            PatchKind::Wall => "wall",
            PatchKind::Symmetry => "symmetry",
            PatchKind::SymmetryPlane => "symmetryPlane",
            PatchKind::Empty => "empty",
            PatchKind::Wedge => "wedge",
            PatchKind::Overset => "overset",
            PatchKind::Cyclic { .. } => "cyclic",
            PatchKind::Mapped { wall: false, .. } => "mappedPatch",
            PatchKind::Mapped { wall: true, .. } => "mappedWall",
        }
    }
}

/// One boundary patch: a name and its type.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Patch {
    pub name: String,
    pub kind: PatchKind,
}

/// The session's boundary naming: types given to names, and the patch that
/// takes every unnamed boundary edge or face.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryNames {
    pub default: Patch,
    pub kinds: BTreeMap<String, PatchKind>,
}

impl Default for BoundaryNames {
    fn default() -> Self {
        BoundaryNames {
            default: Patch {
                name: "walls".to_string(),
                kind: PatchKind::Wall,
            },
            kinds: BTreeMap::new(),
        }
    }
}

impl BoundaryNames {
    /// The patch of a boundary run: its own name if it has one, else the
    /// default patch.
    pub fn patch(&self, name: Option<&str>) -> Patch {
        match name {
            Some(n) => Patch {
                name: n.to_string(),
                kind: match self.kinds.get(n) {
                    Some(k) => k.clone(),
                    None if n == self.default.name => self.default.kind.clone(),
                    None => PatchKind::Patch,
                },
            },
            None => self.default.clone(),
        }
    }
}

/// Interns patches in order of first use.
#[derive(Debug, Clone, Default)]
pub struct PatchList {
    pub patches: Vec<Patch>,
    index: HashMap<String, usize>,
}

impl PatchList {
    pub fn id(&mut self, p: Patch) -> usize {
        if let Some(&i) = self.index.get(&p.name) {
            return i;
        }
        let i = self.patches.len();
        self.index.insert(p.name.clone(), i);
        self.patches.push(p);
        i
    }
    pub fn find(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }
}

/// The patches of a 2D mesh and, for each of its boundary runs
/// (`Mesh::boundary`), the patch it belongs to.
#[derive(Debug, Clone)]
pub struct Patches2 {
    pub list: PatchList,
    pub run_patch: Vec<usize>,
}

impl Patches2 {
    pub fn patches(&self) -> &[Patch] {
        &self.list.patches
    }
    /// Boundary node pairs (sorted) → patch id.
    pub fn side_map(&self, mesh: &Mesh) -> crate::fast_hash::FastMap<(u32, u32), usize> {
        let mut map = crate::fast_hash::FastMap::default();
        for (run, &p) in mesh.boundary.iter().zip(&self.run_patch) {
            for w in run.nodes.windows(2) {
                map.insert((w[0].min(w[1]), w[0].max(w[1])), p);
            }
        }
        map
    }
    /// Node ids of each patch's boundary edges, in run order.
    pub fn edges_of(&self, mesh: &Mesh) -> Vec<Vec<[u32; 2]>> {
        let mut out = vec![Vec::new(); self.list.patches.len()];
        for (run, &p) in mesh.boundary.iter().zip(&self.run_patch) {
            for w in run.nodes.windows(2) {
                out[p].push([w[0], w[1]]);
            }
        }
        out
    }
}

pub fn patches_2d(mesh: &Mesh, names: &BoundaryNames) -> Patches2 {
    let mut list = PatchList::default();
    let run_patch = mesh
        .boundary
        .iter()
        .map(|run| list.id(names.patch(run.named.then_some(run.name.as_str()))))
        .collect();
    Patches2 { list, run_patch }
}

pub use crate::mesh::hex::FaceTag;

/// The patches of a hex mesh (its labelled faces `face_tags` with the
/// names `tag_names` they index) and the patch of each labelled boundary
/// face; boundary faces without a label belong to the default patch.
pub fn patches_3d(
    face_tags: &[FaceTag],
    tag_names: &[Option<String>],
    names: &BoundaryNames,
) -> (PatchList, crate::fast_hash::FastMap<(u32, u8), usize>) {
    let (list, tag_patch) = patch_list_3d(tag_names, names);
    let mut map =
        crate::fast_hash::FastMap::with_capacity_and_hasher(face_tags.len(), Default::default());
    for t in face_tags {
        if let Some(&p) = tag_patch.get(t.tag as usize) {
            map.insert((t.cell, t.face), p);
        }
    }
    (list, map)
}

/// The patches of [`patches_3d`] alone (the default patch last, for
/// faces nobody labelled) and the patch of each tag.
pub fn patch_list_3d(
    tag_names: &[Option<String>],
    names: &BoundaryNames,
) -> (PatchList, Vec<usize>) {
    let mut list = PatchList::default();
    let tag_patch: Vec<usize> = tag_names
        .iter()
        .map(|n| list.id(names.patch(n.as_deref())))
        .collect();
    list.id(names.default.clone());
    (list, tag_patch)
}
