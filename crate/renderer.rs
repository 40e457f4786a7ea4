//! The only module that draws: it paints [`crate::picture`] shapes on a 2D canvas context that
//! the page passes in (so several canvases can live on one page).

use wasm_bindgen::JsValue;
use web_sys::CanvasRenderingContext2d;

pub use crate::picture::BACKGROUND;
use crate::picture::{Align, Drawn, Paint, Rgb, Shape};

fn css(color: Rgb) -> String {
    format!("rgb({}, {}, {})", color[0], color[1], color[2])
}

/// How the whole picture is drawn: the viewport and an emphasis factor for line widths and
/// text sizes (1 normally; larger in the playground's lecture-hall mode).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    /// CSS pixels.
    pub width: f64,
    /// CSS pixels.
    pub height: f64,
    /// Device pixels per CSS pixel: the backing store is `width * pixel_ratio` wide.
    pub pixel_ratio: f64,
    /// Multiplies every line width and text size.
    pub emphasis: f64,
}

fn path(ctx: &CanvasRenderingContext2d, shape: &Shape) -> Result<(), JsValue> {
    ctx.begin_path();
    match shape {
        Shape::Polygon { points } | Shape::Polyline { points } => {
            if let Some(first) = points.first() {
                ctx.move_to(first[0], first[1]);
                for p in &points[1..] {
                    ctx.line_to(p[0], p[1]);
                }
            }
            if matches!(shape, Shape::Polygon { .. }) {
                ctx.close_path();
            }
        }
        Shape::Circle { center, radius } => {
            ctx.arc(
                center[0],
                center[1],
                radius.max(0.0),
                0.0,
                std::f64::consts::TAU,
            )?;
        }
        Shape::Arc {
            center,
            radius,
            start,
            end,
            counterclockwise,
        } => {
            ctx.arc_with_anticlockwise(
                center[0],
                center[1],
                radius.max(0.0),
                *start,
                *end,
                *counterclockwise,
            )?;
        }
        Shape::Text { .. } => {}
    }
    Ok(())
}

fn paint_text(
    ctx: &CanvasRenderingContext2d,
    shape: &Shape,
    paint: &Paint,
    emphasis: f64,
) -> Result<(), JsValue> {
    let Shape::Text {
        at,
        text,
        size,
        align,
        bold,
    } = shape
    else {
        return Ok(());
    };
    ctx.set_font(&format!(
        "{}{:.1}px system-ui, sans-serif",
        if *bold { "bold " } else { "" },
        size * emphasis
    ));
    ctx.set_text_align(match align {
        Align::Left => "left",
        Align::Center => "center",
        Align::Right => "right",
    });
    if let Some((color, alpha, width)) = paint.stroke {
        ctx.set_global_alpha(alpha);
        ctx.set_stroke_style_str(&css(color));
        ctx.set_line_width(width * emphasis);
        ctx.stroke_text(text, at[0], at[1])?;
    }
    if let Some((color, alpha)) = paint.fill {
        ctx.set_global_alpha(alpha);
        ctx.set_fill_style_str(&css(color));
        ctx.fill_text(text, at[0], at[1])?;
    }
    Ok(())
}

/// Clears the canvas to [`BACKGROUND`] and draws `drawn` in order (callers sort them far to
/// near). Drawing is scaled by the pixel ratio, so lines stay sharp on high-DPI screens.
pub fn draw(
    ctx: &CanvasRenderingContext2d,
    drawn: &[Drawn],
    view: Viewport,
) -> Result<(), JsValue> {
    ctx.set_transform(view.pixel_ratio, 0.0, 0.0, view.pixel_ratio, 0.0, 0.0)?;
    ctx.set_global_alpha(1.0);
    ctx.set_fill_style_str(&css(BACKGROUND));
    ctx.fill_rect(0.0, 0.0, view.width, view.height);
    ctx.set_line_cap("round");
    ctx.set_line_join("round");
    ctx.set_text_baseline("middle");
    let dash = js_sys::Array::of2(
        &JsValue::from_f64(6.0 * view.emphasis),
        &JsValue::from_f64(5.0 * view.emphasis),
    );
    let solid = js_sys::Array::new();
    for item in drawn {
        if matches!(item.shape, Shape::Text { .. }) {
            paint_text(ctx, &item.shape, &item.paint, view.emphasis)?;
            continue;
        }
        path(ctx, &item.shape)?;
        if let Some((color, alpha)) = item.paint.fill {
            ctx.set_global_alpha(alpha);
            ctx.set_fill_style_str(&css(color));
            ctx.fill();
        }
        if let Some((color, alpha, width)) = item.paint.stroke {
            ctx.set_line_dash(if item.paint.dashed { &dash } else { &solid })?;
            ctx.set_global_alpha(alpha);
            ctx.set_stroke_style_str(&css(color));
            ctx.set_line_width(width * view.emphasis);
            ctx.stroke();
        }
    }
    ctx.set_line_dash(&solid)?;
    ctx.set_global_alpha(1.0);
    Ok(())
}
