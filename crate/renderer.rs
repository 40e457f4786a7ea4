//! The only module that draws: it paints the primitives of [`crate::scene`] on a 2D canvas
//! context that the page passes in (so several canvases can live on one page).

use web_sys::CanvasRenderingContext2d;

use crate::scene::{Drawn, Primitive, Rgb};

/// The background colour of the scene.
pub const BACKGROUND: Rgb = [18, 22, 33];

/// `color` mixed with white by `amount` in [0, 1], for text that must stand out on the background.
fn lighten(color: Rgb, amount: f64) -> Rgb {
    color.map(|c| (c as f64 + (255.0 - c as f64) * amount).round() as u8)
}

fn css(color: Rgb, scale: f64) -> String {
    let c = |v: u8| ((v as f64 * scale).round().clamp(0.0, 255.0)) as u8;
    format!("rgb({}, {}, {})", c(color[0]), c(color[1]), c(color[2]))
}

/// Clears the canvas and draws `primitives` in order (they come sorted far to near).
///
/// `width` and `height` are the canvas size in CSS pixels and `pixel_ratio` the device pixel
/// ratio: the backing store is expected to be `width * pixel_ratio` by `height * pixel_ratio`
/// device pixels, and drawing is scaled so lines stay sharp on high-DPI screens. Back faces are
/// drawn dimmed and translucent; front faces translucent, so the hidden axes show through.
pub fn draw(
    ctx: &CanvasRenderingContext2d,
    primitives: &[Drawn],
    width: f64,
    height: f64,
    pixel_ratio: f64,
) -> Result<(), wasm_bindgen::JsValue> {
    ctx.set_transform(pixel_ratio, 0.0, 0.0, pixel_ratio, 0.0, 0.0)?;
    ctx.set_global_alpha(1.0);
    ctx.set_fill_style_str(&css(BACKGROUND, 1.0));
    ctx.fill_rect(0.0, 0.0, width, height);
    ctx.set_line_cap("round");
    ctx.set_line_join("round");
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    ctx.set_font("bold 22px system-ui, sans-serif");
    for drawn in primitives {
        match &drawn.primitive {
            Primitive::Face {
                points,
                color,
                light,
                facing,
            } => {
                let Some(first) = points.first() else {
                    continue;
                };
                ctx.begin_path();
                ctx.move_to(first[0], first[1]);
                for p in &points[1..] {
                    ctx.line_to(p[0], p[1]);
                }
                ctx.close_path();
                let (alpha, scale) = if *facing {
                    (0.72, *light)
                } else {
                    (0.35, 0.45 * light)
                };
                ctx.set_global_alpha(alpha);
                ctx.set_fill_style_str(&css(*color, scale));
                ctx.fill();
                ctx.set_global_alpha(if *facing { 0.9 } else { 0.3 });
                ctx.set_stroke_style_str(&css([235, 240, 250], 1.0));
                ctx.set_line_width(1.2);
                ctx.stroke();
            }
            Primitive::Line {
                from,
                to,
                color,
                width,
            } => {
                ctx.set_global_alpha(1.0);
                ctx.set_stroke_style_str(&css(*color, 1.0));
                ctx.set_line_width(*width);
                ctx.begin_path();
                ctx.move_to(from[0], from[1]);
                ctx.line_to(to[0], to[1]);
                ctx.stroke();
            }
            Primitive::Label { at, text, color } => {
                // A background-coloured outline keeps the letter readable over lines and faces.
                ctx.set_global_alpha(1.0);
                ctx.set_stroke_style_str(&css(BACKGROUND, 1.0));
                ctx.set_line_width(5.0);
                ctx.stroke_text(text, at[0], at[1])?;
                ctx.set_fill_style_str(&css(lighten(*color, 0.35), 1.0));
                ctx.fill_text(text, at[0], at[1])?;
            }
        }
    }
    ctx.set_global_alpha(1.0);
    Ok(())
}
