//! The paper's genuine 3D template (Fig. 16), DESIGN.md §2.5.
