//! The canvas a scene draws on, shared by every scene class.

use wasm_bindgen::JsError;
use web_sys::CanvasRenderingContext2d;

use super::js;
use crate::picture::Drawn;
use crate::renderer::{self, Viewport};
use crate::scene;

/// A canvas to draw on: the 2D context the page passed in and its viewport. Every scene class
/// owns one, so several scenes can live on one page.
pub struct Surface {
    pub ctx: CanvasRenderingContext2d,
    pub view: Viewport,
}

impl Surface {
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<Surface, JsError> {
        scene::check_viewport(width, height, pixel_ratio).map_err(js)?;
        Ok(Surface {
            ctx,
            view: Viewport {
                width,
                height,
                pixel_ratio,
                emphasis: 1.0,
            },
        })
    }

    pub fn resize(&mut self, width: f64, height: f64, pixel_ratio: f64) -> Result<(), JsError> {
        scene::check_viewport(width, height, pixel_ratio).map_err(js)?;
        self.view = Viewport {
            width,
            height,
            pixel_ratio,
            ..self.view
        };
        Ok(())
    }

    pub fn set_emphasis(&mut self, emphasis: f64) -> Result<(), JsError> {
        if !(emphasis.is_finite() && (0.5..=4.0).contains(&emphasis)) {
            return Err(JsError::new(
                "the emphasis (line and text scale) must be a number from 0.5 to 4",
            ));
        }
        self.view.emphasis = emphasis;
        Ok(())
    }

    pub fn paint(&self, drawn: &[Drawn]) -> Result<(), JsError> {
        renderer::draw(&self.ctx, drawn, self.view)
            .map_err(|e| JsError::new(&format!("drawing on the canvas failed: {e:?}")))
    }
}

/// The methods every scene class shares, delegated to its `surface` field:
/// `resize(width, height, pixelRatio)` and `setEmphasis(emphasis)`.
macro_rules! surface_methods {
    ($scene:ident) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $scene {
            /// Call after the canvas box changed size; the caller sets the canvas's pixel size to
            /// `width * pixelRatio` by `height * pixelRatio`. On error the old size stays.
            pub fn resize(
                &mut self,
                width: f64,
                height: f64,
                pixel_ratio: f64,
            ) -> Result<(), wasm_bindgen::JsError> {
                self.surface.resize(width, height, pixel_ratio)
            }

            /// Scales line widths and text sizes (1 normally, 1.7 in a lecture hall; 0.5 to 4).
            #[wasm_bindgen(js_name = setEmphasis)]
            pub fn set_emphasis(&mut self, emphasis: f64) -> Result<(), wasm_bindgen::JsError> {
                self.surface.set_emphasis(emphasis)
            }
        }
    };
}
pub(crate) use surface_methods;

/// `camera()` and `setCamera(yaw, pitch)` for a scene class with an orbiting camera, reached
/// from `self` by `$camera` (a place expression such as `self.state.camera`), so a shared
/// link can restore where the viewer stood.
macro_rules! camera_methods {
    ($scene:ident, |$this:ident| $camera:expr) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $scene {
            /// The camera as `[yaw, pitch]` in radians (yaw in `[0, 2 pi)`, pitch in `+-1.5`).
            pub fn camera(&mut self) -> js_sys::Array {
                let $this = self;
                let c = *($camera);
                super::array(&[c.yaw, c.pitch])
            }

            /// Puts the camera at `yaw` and `pitch` radians: the yaw wraps into `[0, 2 pi)`, the
            /// pitch is kept within `+-1.5`. NaN or infinity throws and the camera stays.
            #[wasm_bindgen(js_name = setCamera)]
            pub fn set_camera(
                &mut self,
                yaw: f64,
                pitch: f64,
            ) -> Result<(), wasm_bindgen::JsError> {
                let $this = self;
                ($camera).set_orbit(yaw, pitch).map_err(super::js)
            }
        }
    };
}
pub(crate) use camera_methods;
