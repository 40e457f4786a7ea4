//! The pros-and-cons scene (`pros-cons`) for JavaScript: the shared scene class. Every control
//! of the page is state (the drift experiment, the quaternion being read, the seed of the last
//! "Random q"), so it has no verbs of its own.

use super::scene_class::scene_class;
use crate::scenes::pros_cons::{
    self as scene, ProsConsErrors, ProsConsMemory, ProsConsNamed, ProsConsReading,
    ProsConsReadouts, ProsConsState,
};

scene_class! {
    /// The pros-and-cons scene: memory bars of the real glam types, the drift of N small f32
    /// rotations (log-log plot, with and without renormalizing every k steps) and a small cube
    /// of the quaternion being read, with its axis-angle and Euler decoding in the readouts.
    ///
    /// Conventions: radians; quaternions as `[w, x, y, z]`; `steps` and `interval` are whole
    /// numbers written in decimal (the link's text).
    /// Example: `s.setState({ q: [0, 0, 1, 0] }); s.readouts().reading.angle` is `Math.PI`
    /// about the axis `[0, 1, 0]`.
    ProsConsScene(scene::ProsConsScene) {
        state: ProsConsStateJs = "ProsConsState",
        patch: ProsConsPatchJs = "Partial<ProsConsState>",
        readouts: ProsConsReadoutsJs = "ProsConsReadouts",
        records: [
            ProsConsState,
            ProsConsReading,
            ProsConsErrors,
            ProsConsMemory,
            ProsConsNamed,
            ProsConsReadouts,
        ],
    }
}
