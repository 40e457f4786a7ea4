//! The canvas a scene draws on, shared by every scene class.

use wasm_bindgen::JsError;
use web_sys::CanvasRenderingContext2d;

use super::js;
use crate::picture::Layer;
use crate::renderer::{Painter, Viewport};
use crate::scene;

/// A canvas to draw on: the painter of the 2D context the page passed in, and its viewport.
/// Every scene class owns one, so several scenes can live on one page.
pub struct Surface {
    pub painter: Painter,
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
            painter: Painter::new(ctx),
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

    /// Paints `layers` drawn for `view` (unless `always`, not again when unchanged).
    pub fn paint(&self, layers: Vec<Layer>, view: Viewport, always: bool) -> Result<(), JsError> {
        self.painter.paint(layers, view, always).map_err(|e| {
            JsError::new(&format!(
                "drawing on the canvas failed: {}",
                exception_text(&e)
            ))
        })
    }
}

/// What a JavaScript exception says: its text, or an `Error`'s message (not `{:?}`, which would add
/// Rust's float printing to every module for a number thrown).
fn exception_text(e: &wasm_bindgen::JsValue) -> String {
    use wasm_bindgen::JsCast;
    e.as_string()
        .or_else(|| {
            e.dyn_ref::<js_sys::Error>()
                .map(|x| String::from(x.message()))
        })
        .unwrap_or_else(|| "an exception that is not an Error".to_string())
}
