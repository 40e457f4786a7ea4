//! The quaternion-algebra scene (`algebra`) for JavaScript: the shared scene class, plus the
//! chart's component order (a setting of the reader: `setReading`) and the state a preset
//! gives.

use wasm_bindgen::prelude::*;

use super::js_error;
use super::scene_class::scene_class;
use crate::scenes::algebra::{
    self as scene, AlgebraReadouts, AlgebraState, BasisCell, BasisPair, Differs, Preset,
};

scene_class! {
    /// The quaternion-algebra scene: `p` and `q` with `p + q`, `pq`, `qp` (and where they
    /// differ), the matrix `P` of `p` with `pq = P q`, and `q*`, `|q|`, `q^-1 = q* / |q|^2`, the
    /// table of `1, i, j, k`; drawn as a bar chart of the components of `p`, `q`, `pq` and `qp`.
    ///
    /// Conventions: quaternions as `[w, x, y, z]` (the lecture's order).
    /// Example: `s.setState({ p: [1, 2, 3, 4], q: [5, 6, 7, 8] }); s.readouts().pq` is
    /// `[-60, 12, 30, 24]` and `s.readouts().qp` is `[-60, 20, 14, 32]`.
    AlgebraScene(scene::AlgebraScene) {
        state: AlgebraStateJs = "AlgebraState",
        patch: AlgebraPatchJs = "Partial<AlgebraState>",
        readouts: AlgebraReadoutsJs = "AlgebraReadouts",
        records: [Differs, BasisCell, BasisPair, AlgebraState, AlgebraReadouts],
    }
}

#[wasm_bindgen]
impl AlgebraScene {
    /// The state a preset gives from the current one, for `setState` (which refuses, by name, a
    /// pair whose products overflow): `"ij"` (p = i, q = j), `"ji"`, `"commute"` (q = p),
    /// `"worked-example"` ((1, 2, 3, 4) and (5, 6, 7, 8)), `"negate-q"` (q to -q), `"zero-q"`,
    /// `"unit-q"` (q = (1/2, 1/2, 1/2, 1/2), whose inverse is its conjugate), `"quarter-turns-x"` (p = q = 90 degrees about x), `"reset"`. Throws for another name.
    #[wasm_bindgen(js_name = presetState)]
    pub fn preset_state(&self, name: &str) -> Result<AlgebraStateJs, JsError> {
        let preset = Preset::parse(name).ok_or_else(|| {
            let names: Vec<&str> = Preset::ALL.iter().map(|p| p.name()).collect();
            JsError::new(&format!(
                "unknown preset \"{}\": use one of {}",
                name.chars().take(30).collect::<String>(),
                names.join(", ")
            ))
        })?;
        let state = self.scene.preset_state(preset).map_err(js_error)?;
        Ok(super::js::to_js(&crate::record::Field::to_value(&state)).unchecked_into())
    }
}
