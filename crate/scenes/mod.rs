//! The playground's scenes as pure math: each module holds a scene's state, validates its
//! inputs, computes its readouts with the core's formulas and lists the shapes to draw
//! ([`crate::picture`]). No web types here, so every scene is tested natively too; the scene
//! classes in [`crate::bindings`] wrap these for JavaScript, all through one contract,
//! [`Scene`].
//!
//! The order of the scenes on the page is stated once, in `web/scenes/index.js`.

pub mod algebra;
pub mod axis_angle;
pub mod benchmark;
pub mod calculator;
pub mod complex;
pub mod conventions;
pub mod gimbal;
pub mod hypersphere;
pub mod pros_cons;
pub mod slerp;

use crate::error::{MathError, MathResult};
use crate::picture::{Drawn, Layer, LayerKey, Viewport};
use crate::record::{Patch, Record, Refusal};
use crate::scene::Camera;

/// The contract every scene keeps, so that one binding ([`crate::bindings`]'s `scene_class!`)
/// and one JavaScript scene kit serve them all.
///
/// - **State as given.** [`Scene::State`] is what a link says, field for field (the link's
///   parameter names are its JavaScript names): an axis as typed, not normalized; an angle as
///   typed, not wrapped. `set_state(s.state().into())` changes nothing and
///   `state()` gives back exactly what was set. Derived values (the unit axis, the quaternion)
///   are computed when read.
/// - **Defaults in one place.** `Default` is the only place a scene's defaults are written;
///   JavaScript reads them with [`Scene::defaults`].
/// - **Partial updates with refusals.** [`Scene::set_state`] takes the fields to change; a
///   field the scene cannot take is refused by name with a message for a student, and its value
///   before stays. The other fields are still applied.
/// - **Named readouts.** Every number the page shows comes from [`Scene::readouts`], a record
///   with named fields.
pub trait Scene: Default {
    /// The state as given (a [`crate::record!`] with `patch`).
    type State: Record + Clone + PartialEq + std::fmt::Debug;
    /// The partial update of [`Scene::State`].
    type Patch: Patch + From<Self::State>;
    /// Every number the page shows, named.
    type Readouts: Record;

    /// The state as given.
    fn state(&self) -> Self::State;

    /// Applies the fields of `patch` that are `Some`; returns one [`Refusal`] per field it
    /// could not take (that field keeps its value before).
    fn set_state(&mut self, patch: Self::Patch) -> Vec<Refusal>;

    /// The readouts of the current state.
    fn readouts(&self) -> Self::Readouts;

    /// Moves the animation on by `dt` seconds (scenes without one do nothing).
    ///
    /// Errors: a non-finite `dt` gives [`MathError::NotFinite`].
    fn advance(&mut self, dt: f64) -> MathResult<()> {
        crate::error::finite("the time step", dt).map(|_| ())
    }

    /// The shapes of one frame on `view` (CSS pixels; text and lines scaled by its emphasis).
    fn frame(&self, view: &Viewport) -> MathResult<Vec<Drawn>>;

    /// The picture of one frame as layers drawn in order: by default one live layer, the shapes
    /// of [`Scene::frame`]. A scene whose picture is partly still from frame to frame returns
    /// its still parts as kept layers ([`Layer::kept`], with a key of the inputs they are drawn
    /// from); `kept(index, key)` says whether the renderer still has layer `index` drawn with
    /// `key` on this viewport, and then its shapes may be left out (an empty `drawn`).
    /// [`Scene::frame`] stays the whole picture, as one list.
    fn layers(
        &self,
        view: &Viewport,
        _kept: &dyn Fn(usize, LayerKey) -> bool,
    ) -> MathResult<Vec<Layer>> {
        Ok(vec![Layer::live(self.frame(view)?)])
    }

    /// The viewport the renderer draws the frame with: `view`, unless the scene fits the
    /// emphasis to its layout (then text and lines are drawn with that emphasis).
    fn painted(&self, view: &Viewport) -> Viewport {
        *view
    }

    /// The orbiting camera, for scenes that have one.
    fn camera_mut(&mut self) -> Option<&mut Camera> {
        None
    }

    /// Labels on the canvas in degrees (`true`) or radians: the page's angle unit. It is a
    /// setting of the reader, not part of the state.
    fn set_degrees(&mut self, _degrees: bool) {}

    /// Labels on the canvas list quaternion components as (x, y, z, w) (`true`) or the
    /// lecture's (w, x, y, z): the page's component order, also a setting of the reader.
    fn set_xyzw(&mut self, _xyzw: bool) {}

    /// The state of a new scene: its defaults.
    fn defaults() -> Self::State {
        Self::default().state()
    }
}

/// Collects the refusals of a [`Scene::set_state`]: `refusals.check(name, result)` keeps the
/// error of `result`, if any, under the parameter's name.
#[derive(Debug, Default)]
pub struct Refusals(pub Vec<Refusal>);

impl Refusals {
    /// Records `result`'s error (if any) as the refusal of `name`.
    pub fn check(&mut self, name: &'static str, result: MathResult<()>) {
        if let Err(e) = result {
            self.refuse(name, e);
        }
    }

    /// Records `error` as the refusal of `name`.
    pub fn refuse(&mut self, name: &'static str, error: MathError) {
        self.0.push(Refusal {
            name,
            message: error.to_string(),
        });
    }

    /// Records a refusal of `name` with its own `message`.
    pub fn say(&mut self, name: &'static str, message: impl Into<String>) {
        self.0.push(Refusal {
            name,
            message: message.into(),
        });
    }

    /// The refusals collected.
    pub fn into_vec(self) -> Vec<Refusal> {
        self.0
    }
}

/// One of `names` as an index (a choice in a state, such as the traced axis "x", "y", "z").
///
/// Errors: another text gives a message listing the choices, for [`Refusals::say`].
pub fn choice_index(what: &str, names: &[&str], given: &str) -> Result<usize, String> {
    names.iter().position(|n| *n == given).ok_or_else(|| {
        format!(
            "{what} must be one of {}, not \"{}\"",
            names.join(", "),
            given.chars().take(20).collect::<String>()
        )
    })
}
