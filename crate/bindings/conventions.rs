//! The conventions scene (`conventions`) for JavaScript: the shared scene class. `R_q` for
//! column vectors next to its transpose for row vectors, and a right-hand-rule picture; every
//! change is state, so there are no verbs of its own.

use super::scene_class::scene_class;
use crate::scenes::conventions::{self as scene, ConventionsReadouts, ConventionsState};

scene_class! {
    /// The conventions scene: a rotation (axis and angle) and a vector `v`, with `v'` computed
    /// the lecture's way (`v' = R_q v`, column vectors) and a row-vector library's way
    /// (`v' = v R_q^T`); drawn as a right-hand-rule picture.
    ///
    /// Conventions: radians; quaternions as `[w, x, y, z]` (the page shows them in either
    /// order); matrices as 16 numbers row by row, as printed; right-handed. Example:
    /// `s.setState({ axis: [0, 0, 1], angle: Math.PI / 2, vector: [1, 0, 0] });
    /// s.readouts().columnImage` is `[0, 1, 0]`.
    ConventionsScene(scene::ConventionsScene) {
        state: ConventionsStateJs = "ConventionsState",
        patch: ConventionsPatchJs = "Partial<ConventionsState>",
        readouts: ConventionsReadoutsJs = "ConventionsReadouts",
        records: [ConventionsState, ConventionsReadouts],
    }
}
