//! The spinning cube of the minimal page, as a scene class.

use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{finite_all, js, vector, Quaternion};
use crate::scene::{self, Camera, Spinner};

/// The minimal page's scene: a cube with labelled body axes turning about a chosen axis, drawn on
/// the 2D context the page passes in (several scenes can share a page).
#[wasm_bindgen]
pub struct SpinScene {
    surface: Surface,
    spinner: Spinner,
    camera: Camera,
}

#[wasm_bindgen]
impl SpinScene {
    /// `new SpinScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS pixels.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<SpinScene, JsError> {
        Ok(SpinScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            spinner: Spinner::default(),
            camera: Camera::default(),
        })
    }

    /// Sets the rotation axis (normalized). Throws for the zero axis; the old axis stays.
    #[wasm_bindgen(js_name = setAxis)]
    pub fn set_axis(&mut self, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        self.spinner
            .set_axis(vector("the axis", x, y, z)?)
            .map_err(js)
    }

    /// Sets the angular speed in radians per second (negative turns the other way).
    #[wasm_bindgen(js_name = setSpeed)]
    pub fn set_speed(&mut self, radians_per_second: f64) -> Result<(), JsError> {
        self.spinner.set_speed(radians_per_second).map_err(js)
    }

    /// Sets the angle turned, in radians.
    #[wasm_bindgen(js_name = setAngle)]
    pub fn set_angle(&mut self, angle: f64) -> Result<(), JsError> {
        self.spinner.set_angle(angle).map_err(js)
    }

    /// The angle turned so far, radians in [0, 2 pi).
    #[wasm_bindgen(getter)]
    pub fn angle(&self) -> f64 {
        self.spinner.angle()
    }

    /// Orbits the camera by `d_yaw` and `d_pitch` radians (pitch kept within +-1.5).
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> Result<(), JsError> {
        finite_all("the orbit", &["yaw", "pitch"], &[d_yaw, d_pitch])?;
        self.camera.yaw = (self.camera.yaw + d_yaw).rem_euclid(std::f64::consts::TAU);
        self.camera.pitch = (self.camera.pitch + d_pitch).clamp(-1.5, 1.5);
        Ok(())
    }

    /// Puts the camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.camera = Camera::default();
    }

    /// The current orientation, `rotationAxis(axis, angle)`.
    pub fn orientation(&self) -> Quaternion {
        Quaternion(self.spinner.orientation())
    }

    /// Advances by `dt` seconds and draws one frame.
    pub fn frame(&mut self, dt: f64) -> Result<(), JsError> {
        self.spinner.advance(dt).map_err(js)?;
        self.draw()
    }

    /// Draws the current state without advancing.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = scene::spinner_frame(
            self.spinner.orientation(),
            self.spinner.axis(),
            &self.camera,
            v.width,
            v.height,
        )
        .map_err(js)?;
        self.surface.paint(&drawn)
    }
}

super::surface::surface_methods!(SpinScene);
super::surface::camera_methods!(SpinScene, |this| &mut this.camera);
