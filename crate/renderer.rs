//! The only module that draws: it paints [`crate::picture`] shapes on a 2D canvas context that
//! the page passes in (so several canvases can live on one page).

use wasm_bindgen::JsValue;
use web_sys::CanvasRenderingContext2d;

pub use crate::picture::BACKGROUND;
use crate::picture::{Align, Drawn, Paint, Rgb, Shape};

fn css(color: Rgb) -> String {
    format!("rgb({}, {}, {})", color[0], color[1], color[2])
}

/// The canvas state last set, so that a frame of hundreds of shapes crosses into the browser
/// only when a colour, opacity or width actually changes.
#[derive(Default)]
struct Pen {
    fill: Option<Rgb>,
    stroke: Option<Rgb>,
    alpha: Option<f64>,
    width: Option<f64>,
    dashed: Option<bool>,
    /// Bold, and the size in tenths of a pixel.
    font: Option<(bool, i64)>,
    align: Option<Align>,
}

impl Pen {
    fn fill(&mut self, ctx: &CanvasRenderingContext2d, color: Rgb) {
        if self.fill != Some(color) {
            ctx.set_fill_style_str(&css(color));
            self.fill = Some(color);
        }
    }

    fn stroke(&mut self, ctx: &CanvasRenderingContext2d, color: Rgb) {
        if self.stroke != Some(color) {
            ctx.set_stroke_style_str(&css(color));
            self.stroke = Some(color);
        }
    }

    fn alpha(&mut self, ctx: &CanvasRenderingContext2d, alpha: f64) {
        if self.alpha != Some(alpha) {
            ctx.set_global_alpha(alpha);
            self.alpha = Some(alpha);
        }
    }

    fn width(&mut self, ctx: &CanvasRenderingContext2d, width: f64) {
        if self.width != Some(width) {
            ctx.set_line_width(width);
            self.width = Some(width);
        }
    }
}

pub use crate::picture::Viewport;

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
    pen: &mut Pen,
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
    let font = (*bold, (size * emphasis * 10.0).round() as i64);
    if pen.font != Some(font) {
        ctx.set_font(&format!(
            "{}{:.1}px system-ui, sans-serif",
            if *bold { "bold " } else { "" },
            font.1 as f64 / 10.0
        ));
        pen.font = Some(font);
    }
    if pen.align != Some(*align) {
        ctx.set_text_align(match align {
            Align::Left => "left",
            Align::Center => "center",
            Align::Right => "right",
        });
        pen.align = Some(*align);
    }
    if let Some((color, alpha, width)) = paint.stroke {
        pen.alpha(ctx, alpha);
        pen.stroke(ctx, color);
        pen.width(ctx, width * emphasis);
        ctx.stroke_text(text, at[0], at[1])?;
    }
    if let Some((color, alpha)) = paint.fill {
        pen.alpha(ctx, alpha);
        pen.fill(ctx, color);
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
    ctx.set_line_dash(&solid)?;
    let mut pen = Pen {
        alpha: Some(1.0),
        dashed: Some(false),
        ..Pen::default()
    };
    for item in drawn {
        if matches!(item.shape, Shape::Text { .. }) {
            paint_text(ctx, &mut pen, &item.shape, &item.paint, view.emphasis)?;
            continue;
        }
        path(ctx, &item.shape)?;
        if let Some((color, alpha)) = item.paint.fill {
            pen.alpha(ctx, alpha);
            pen.fill(ctx, color);
            ctx.fill();
        }
        if let Some((color, alpha, width)) = item.paint.stroke {
            if pen.dashed != Some(item.paint.dashed) {
                ctx.set_line_dash(if item.paint.dashed { &dash } else { &solid })?;
                pen.dashed = Some(item.paint.dashed);
            }
            pen.alpha(ctx, alpha);
            pen.stroke(ctx, color);
            pen.width(ctx, width * view.emphasis);
            ctx.stroke();
        }
    }
    ctx.set_line_dash(&solid)?;
    ctx.set_global_alpha(1.0);
    Ok(())
}
