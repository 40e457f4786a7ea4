//! One binding for every scene: [`scene_class!`] wraps a [`crate::scenes::Scene`] as a
//! JavaScript class with the methods all scenes share. A scene's own binding file adds only the
//! verbs that are not state (dragging a point, turning an orientation, picking).
//!
//! The class `XScene` has (TypeScript types generated from the scene's records):
//! - `new XScene(ctx, width, height, pixelRatio)`: draws on the 2D context the page passes in,
//!   so several scenes can live on one page; `width`, `height` in CSS pixels;
//! - `XScene.defaults(): XState`: the state of a new scene (the only place defaults are kept);
//! - `state(): XState`: the state as given, field names as in a link;
//! - `setState(patch: Partial<XState>): Refusal[]`: applies the fields given; each field it
//!   cannot take comes back as `{ name, message }` and keeps its value before; throws only if
//!   `patch` is not an object;
//! - `readouts(): XReadouts`: every number the page shows, named;
//! - `frame(dt)`: advances the animation by `dt` seconds and draws; `draw()` draws only;
//! - `orbit(dYaw, dPitch)`: turns the camera (radians; throws in scenes without one);
//! - `setReading(unit, order)`: how canvas labels read, the page's settings (`"rad"` or
//!   `"deg"`; `"wxyz"` or `"xyzw"`);
//! - `resize(width, height, pixelRatio)`, `setEmphasis(e)` (1 normally, 1.7 in a lecture hall).
//!
//! Everything that crosses is a plain JavaScript value: nothing to `free()` but the class.

/// `scene_class!(Doc; XScene(Rust scene type), "XState", "XReadouts", [extra records])`.
macro_rules! scene_class {
    (
        $(#[$meta:meta])*
        $class:ident($scene:ty) {
            state: $state_js:ident = $state_ts:tt,
            patch: $patch_js:ident = $patch_ts:tt,
            readouts: $readouts_js:ident = $readouts_ts:tt,
            records: [$($record:ty),* $(,)?] $(,)?
        }
    ) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        extern "C" {
            #[wasm_bindgen(typescript_type = $state_ts)]
            pub type $state_js;
            #[wasm_bindgen(typescript_type = $patch_ts)]
            pub type $patch_js;
            #[wasm_bindgen(typescript_type = $readouts_ts)]
            pub type $readouts_js;
        }

        $(
            const _: &str = <$record as $crate::record::Record>::NAME;
            const _: () = {
                #[wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
                const DECLARATION: &'static str = <$record as $crate::record::Record>::DECLARATION;
            };
        )*

        $(#[$meta])*
        #[wasm_bindgen::prelude::wasm_bindgen]
        pub struct $class {
            surface: $crate::bindings::surface::Surface,
            scene: $scene,
        }

        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $class {
            /// A new scene with its defaults, drawing on `ctx` (`width` x `height` CSS pixels,
            /// `pixelRatio` device pixels per CSS pixel).
            #[wasm_bindgen(constructor)]
            pub fn new(
                ctx: web_sys::CanvasRenderingContext2d,
                width: f64,
                height: f64,
                pixel_ratio: f64,
            ) -> Result<$class, wasm_bindgen::JsError> {
                Ok($class {
                    surface: $crate::bindings::surface::Surface::new(ctx, width, height, pixel_ratio)?,
                    scene: <$scene as Default>::default(),
                })
            }

            /// The state of a new scene (its defaults), field names as in a link.
            pub fn defaults() -> $state_js {
                use wasm_bindgen::JsCast;
                let state = <$scene as $crate::scenes::Scene>::defaults();
                $crate::bindings::js::to_js(&$crate::record::Field::to_value(&state)).unchecked_into()
            }

            /// The state as given, field names as in a link.
            pub fn state(&self) -> $state_js {
                use wasm_bindgen::JsCast;
                let state = $crate::scenes::Scene::state(&self.scene);
                $crate::bindings::js::to_js(&$crate::record::Field::to_value(&state)).unchecked_into()
            }

            /// Applies the fields of `patch` that are given; returns `{ name, message }` for each
            /// field refused (it keeps its value before). Throws if `patch` is not an object.
            #[wasm_bindgen(js_name = setState)]
            pub fn set_state(&mut self, patch: &$patch_js) -> Result<$crate::bindings::Refusals, wasm_bindgen::JsError> {
                use wasm_bindgen::JsCast;
                let (patch, mut refused) = $crate::bindings::js::read_patch(patch)
                    .map_err(|e| wasm_bindgen::JsError::new(&e))?;
                refused.extend($crate::scenes::Scene::set_state(&mut self.scene, patch));
                Ok($crate::bindings::js::refusals_to_js(&refused).unchecked_into())
            }

            /// Every number the page shows, named.
            pub fn readouts(&self) -> $readouts_js {
                use wasm_bindgen::JsCast;
                let r = $crate::scenes::Scene::readouts(&self.scene);
                $crate::bindings::js::to_js(&$crate::record::Field::to_value(&r)).unchecked_into()
            }

            /// Advances the animation by `dt` seconds and draws. Throws for a non-finite `dt`.
            pub fn frame(&mut self, dt: f64) -> Result<(), wasm_bindgen::JsError> {
                $crate::scenes::Scene::advance(&mut self.scene, dt).map_err($crate::bindings::js_error)?;
                self.paint(true)
            }

            /// Draws the current state (nothing, if the picture is the one drawn last).
            pub fn draw(&self) -> Result<(), wasm_bindgen::JsError> {
                self.paint(false)
            }

            /// Turns the camera by `dYaw` and `dPitch` radians (pitch kept within +-1.5).
            /// Throws for NaN or Infinity, or in a scene without a camera.
            pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> Result<(), wasm_bindgen::JsError> {
                match $crate::scenes::Scene::camera_mut(&mut self.scene) {
                    Some(camera) => camera.orbit(d_yaw, d_pitch).map_err($crate::bindings::js_error),
                    None => Err(wasm_bindgen::JsError::new("this scene has no camera to orbit")),
                }
            }

            /// How labels on the canvas read, the page's settings: angles in `unit` (`"rad"` or
            /// `"deg"`), quaternion components in `order` (`"wxyz"`, the lecture's, or `"xyzw"`).
            /// Throws for any other text; the labels stay as they were.
            #[wasm_bindgen(js_name = setReading)]
            pub fn set_reading(&mut self, unit: &str, order: &str) -> Result<(), wasm_bindgen::JsError> {
                if !matches!(unit, "rad" | "deg") || !matches!(order, "wxyz" | "xyzw") {
                    return Err(wasm_bindgen::JsError::new(
                        "the reading is an angle unit \"rad\" or \"deg\" and a component order \"wxyz\" or \"xyzw\"",
                    ));
                }
                $crate::scenes::Scene::set_degrees(&mut self.scene, unit == "deg");
                $crate::scenes::Scene::set_xyzw(&mut self.scene, order == "xyzw");
                Ok(())
            }

            /// Call after the canvas box changed size; the caller sets the canvas's pixel size
            /// to `width * pixelRatio` by `height * pixelRatio`. On error the old size stays.
            pub fn resize(&mut self, width: f64, height: f64, pixel_ratio: f64) -> Result<(), wasm_bindgen::JsError> {
                self.surface.resize(width, height, pixel_ratio)
            }

            /// Scales line widths and text sizes (1 normally, 1.7 in a lecture hall; 0.5 to 4).
            #[wasm_bindgen(js_name = setEmphasis)]
            pub fn set_emphasis(&mut self, emphasis: f64) -> Result<(), wasm_bindgen::JsError> {
                self.surface.set_emphasis(emphasis)
            }
        }

        impl $class {
            /// Paints the picture's layers; the ones the painter still has are left out.
            fn paint(&self, always: bool) -> Result<(), wasm_bindgen::JsError> {
                let view = $crate::scenes::Scene::painted(&self.scene, &self.surface.view);
                let painter = &self.surface.painter;
                let layers = $crate::scenes::Scene::layers(&self.scene, &self.surface.view, &|i, key| {
                    painter.has(i, key, view)
                })
                .map_err($crate::bindings::js_error)?;
                self.surface.paint(layers, view, always)
            }
        }
    };
}
pub(crate) use scene_class;
