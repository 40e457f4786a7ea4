//! The only module that draws: it paints [`crate::picture`] shapes on a 2D canvas context that
//! the page passes in (so several canvases can live on one page).
//!
//! [`draw`] paints one list of shapes. A [`Painter`] paints a scene's [`Layer`]s: it keeps the
//! pixels of each kept layer in an offscreen canvas of its own (redrawn only when the layer's
//! key or the viewport changes) and copies them in, so what is still from frame to frame is
//! rasterized once; and it leaves the canvas alone when asked to draw the very picture it drew
//! last.
//!
//! Line ends are square and joins mitred (bevelled past a miter length of 2): on this many
//! short segments they rasterize about twice as fast as round ones, and at these widths (1 to
//! 7 px, pieces that meet end to end) they look the same.

use std::cell::RefCell;
use std::collections::HashMap;

use js_sys::{Function, Reflect};
use wasm_bindgen::{JsCast, JsValue};
use web_sys::CanvasRenderingContext2d;

pub use crate::picture::BACKGROUND;
use crate::picture::{Align, Drawn, Layer, LayerKey, Paint, Rgb, Shape};

fn css(color: Rgb) -> String {
    format!("rgb({}, {}, {})", color[0], color[1], color[2])
}

thread_local! {
    /// The CSS text of each colour used, as a JavaScript string made once: a frame sets a
    /// colour hundreds of times, and a string from Rust is decoded anew each time it crosses.
    static CSS: RefCell<HashMap<Rgb, JsValue>> = RefCell::new(HashMap::new());
}

/// `color`'s CSS text as a JavaScript string, from [`CSS`] (emptied past 4096 colours).
fn css_value(color: Rgb) -> JsValue {
    CSS.with(|cache| {
        let mut cache = cache.borrow_mut();
        if cache.len() > 4096 {
            cache.clear();
        }
        cache
            .entry(color)
            .or_insert_with(|| JsValue::from_str(&css(color)))
            .clone()
    })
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
    // The setters that take any JavaScript value are deprecated in web-sys only in favour of
    // the typed ones (a string, a gradient, a pattern); a string value is what they take.
    #[allow(deprecated)]
    fn fill(&mut self, ctx: &CanvasRenderingContext2d, color: Rgb) {
        if self.fill != Some(color) {
            ctx.set_fill_style(&css_value(color));
            self.fill = Some(color);
        }
    }

    #[allow(deprecated)]
    fn stroke(&mut self, ctx: &CanvasRenderingContext2d, color: Rgb) {
        if self.stroke != Some(color) {
            ctx.set_stroke_style(&css_value(color));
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
        // The size in tenths of a pixel, written with integers (`12.3px`): no float printing.
        ctx.set_font(&format!(
            "{}{}.{}px system-ui, sans-serif",
            if *bold { "bold " } else { "" },
            font.1.div_euclid(10),
            font.1.rem_euclid(10)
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
    shapes(ctx, drawn, view)
}

/// Draws `drawn` in order over what the canvas holds, scaled by the pixel ratio.
fn shapes(ctx: &CanvasRenderingContext2d, drawn: &[Drawn], view: Viewport) -> Result<(), JsValue> {
    ctx.set_transform(view.pixel_ratio, 0.0, 0.0, view.pixel_ratio, 0.0, 0.0)?;
    ctx.set_global_alpha(1.0);
    ctx.set_line_cap("square");
    ctx.set_line_join("miter");
    ctx.set_miter_limit(2.0);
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

/// The pixels of one kept layer: an offscreen canvas of the viewport's backing store, and the
/// key and viewport it was last drawn with (`None`: not drawn yet).
struct KeptLayer {
    drawn: Option<(LayerKey, Viewport)>,
    size: (u32, u32),
    canvas: JsValue,
    ctx: CanvasRenderingContext2d,
}

/// Whether two pictures show the same: kept layers by key, live layers shape by shape.
fn same(a: &[Layer], b: &[Layer]) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| match (x.key, y.key) {
            (Some(k), Some(l)) => k == l,
            (None, None) => x.drawn == y.drawn,
            _ => false,
        })
}

/// Paints a scene's layers on the 2D context `ctx`, keeping the pixels of its kept layers.
pub struct Painter {
    ctx: CanvasRenderingContext2d,
    kept: RefCell<Vec<Option<KeptLayer>>>,
    last: RefCell<Option<(Viewport, Vec<Layer>)>>,
    /// `OffscreenCanvas` and the context's `drawImage`, where the browser has them; without
    /// them every layer is drawn every frame.
    offscreen: Option<(Function, Function)>,
}

/// The device pixels of `view`'s backing store, as the page sizes the canvas.
fn backing(view: Viewport) -> (u32, u32) {
    let px = |css: f64| (css * view.pixel_ratio).round().max(1.0) as u32;
    (px(view.width), px(view.height))
}

impl Painter {
    /// A painter for `ctx` (the scene's canvas).
    pub fn new(ctx: CanvasRenderingContext2d) -> Painter {
        let offscreen = (|| {
            let class = Reflect::get(&js_sys::global(), &"OffscreenCanvas".into()).ok()?;
            let draw_image = Reflect::get(&ctx, &"drawImage".into()).ok()?;
            Some((class.dyn_into().ok()?, draw_image.dyn_into().ok()?))
        })();
        Painter {
            ctx,
            kept: RefCell::new(Vec::new()),
            last: RefCell::new(None),
            offscreen,
        }
    }

    /// The context it paints on.
    pub fn ctx(&self) -> &CanvasRenderingContext2d {
        &self.ctx
    }

    /// Whether the painter still has layer `index` drawn with `key` on `view`: then a scene may
    /// leave that layer's shapes out.
    pub fn has(&self, index: usize, key: LayerKey, view: Viewport) -> bool {
        self.offscreen.is_some()
            && self
                .kept
                .borrow()
                .get(index)
                .and_then(|k| k.as_ref())
                .is_some_and(|k| k.drawn == Some((key, view)))
    }

    /// An offscreen canvas of `size` device pixels with its 2D context.
    fn offscreen_canvas(&self, size: (u32, u32)) -> Result<KeptLayer, JsValue> {
        let Some((class, _)) = self.offscreen.as_ref() else {
            return Err(JsValue::from_str("no OffscreenCanvas"));
        };
        let canvas =
            Reflect::construct(class, &js_sys::Array::of2(&size.0.into(), &size.1.into()))?;
        let get_context: Function = Reflect::get(&canvas, &"getContext".into())?.dyn_into()?;
        let ctx = get_context.call1(&canvas, &"2d".into())?;
        if ctx.is_null() {
            return Err(JsValue::from_str("an OffscreenCanvas gave no 2D context"));
        }
        Ok(KeptLayer {
            drawn: None,
            size,
            canvas,
            // Its methods are those of the page's 2D context, called by name.
            ctx: ctx.unchecked_into(),
        })
    }

    /// Clears the canvas to [`BACKGROUND`] and paints `layers` in order: a kept layer from its
    /// pixels (drawn first if its key or the viewport changed), a live layer shape by shape.
    /// Unless `always`, a picture equal to the last one painted (same viewport, same layers) is
    /// not painted again.
    pub fn paint(&self, layers: Vec<Layer>, view: Viewport, always: bool) -> Result<(), JsValue> {
        if !always {
            if let Some((last_view, last)) = self.last.borrow().as_ref() {
                if *last_view == view && same(last, &layers) {
                    return Ok(());
                }
            }
        }
        let ctx = &self.ctx;
        ctx.set_transform(view.pixel_ratio, 0.0, 0.0, view.pixel_ratio, 0.0, 0.0)?;
        ctx.set_global_alpha(1.0);
        ctx.set_fill_style_str(&css(BACKGROUND));
        ctx.fill_rect(0.0, 0.0, view.width, view.height);
        let mut kept = self.kept.borrow_mut();
        if kept.len() < layers.len() {
            kept.resize_with(layers.len(), || None);
        }
        for (index, layer) in layers.iter().enumerate() {
            let (Some(key), Some((_, draw_image))) = (layer.key, self.offscreen.as_ref()) else {
                shapes(ctx, &layer.drawn, view)?;
                continue;
            };
            let size = backing(view);
            if kept[index].as_ref().is_none_or(|k| k.size != size) {
                kept[index] = Some(self.offscreen_canvas(size)?);
            }
            let Some(k) = kept[index].as_mut() else {
                continue;
            };
            if k.drawn != Some((key, view)) {
                k.ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)?;
                k.ctx
                    .clear_rect(0.0, 0.0, f64::from(size.0), f64::from(size.1));
                shapes(&k.ctx, &layer.drawn, view)?;
                k.drawn = Some((key, view));
            }
            ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)?;
            ctx.set_global_alpha(1.0);
            draw_image.call3(ctx, &k.canvas, &0.into(), &0.into())?;
        }
        ctx.set_transform(view.pixel_ratio, 0.0, 0.0, view.pixel_ratio, 0.0, 0.0)?;
        kept.truncate(layers.len());
        *self.last.borrow_mut() = Some((view, layers));
        Ok(())
    }
}
