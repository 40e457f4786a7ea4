//! The drawing vocabulary shared by every scene: shapes in screen coordinates (CSS pixels, y
//! down, as on a canvas) with a paint and a depth, which the renderer draws far to near.
//!
//! Scenes are pure math that produce a `Vec<Drawn>`; only [`crate::renderer`] touches the canvas.

/// An RGB colour.
pub type Rgb = [u8; 3];

/// Horizontal alignment of a text around its anchor point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    Left,
    Center,
    Right,
}

/// A shape in screen coordinates (CSS pixels).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A closed polygon.
    Polygon { points: Vec<[f64; 2]> },
    /// An open polyline (two points make a line segment).
    Polyline { points: Vec<[f64; 2]> },
    /// A full circle.
    Circle { center: [f64; 2], radius: f64 },
    /// A circular arc from angle `start` to `end` (radians, measured on screen with y down, so a
    /// positive angle turns clockwise as seen); `counterclockwise` as in canvas's `arc`.
    Arc {
        center: [f64; 2],
        radius: f64,
        start: f64,
        end: f64,
        counterclockwise: bool,
    },
    /// A text, vertically centred on `at`.
    Text {
        at: [f64; 2],
        text: String,
        size: f64,
        align: Align,
        bold: bool,
    },
}

impl Shape {
    /// The same shape with every point mapped by `point` and every radius by `radius` (text
    /// sizes and arc angles stay): to scale a picture, or to move it to another place.
    ///
    /// Example: `shape.map_points(|[x, y]| [x + 10.0, y], |r| r)` moves it 10 px right.
    pub fn map_points(
        self,
        point: impl Fn([f64; 2]) -> [f64; 2],
        radius: impl Fn(f64) -> f64,
    ) -> Shape {
        match self {
            Shape::Polygon { points } => Shape::Polygon {
                points: points.into_iter().map(&point).collect(),
            },
            Shape::Polyline { points } => Shape::Polyline {
                points: points.into_iter().map(&point).collect(),
            },
            Shape::Circle { center, radius: r } => Shape::Circle {
                center: point(center),
                radius: radius(r),
            },
            Shape::Arc {
                center,
                radius: r,
                start,
                end,
                counterclockwise,
            } => Shape::Arc {
                center: point(center),
                radius: radius(r),
                start,
                end,
                counterclockwise,
            },
            Shape::Text {
                at,
                text,
                size,
                align,
                bold,
            } => Shape::Text {
                at: point(at),
                text,
                size,
                align,
                bold,
            },
        }
    }
}

/// How a shape is filled and outlined. Alphas are in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Paint {
    pub fill: Option<(Rgb, f64)>,
    pub stroke: Option<(Rgb, f64, f64)>,
    pub dashed: bool,
}

impl Paint {
    /// An opaque outline of `width` pixels.
    pub const fn stroke(color: Rgb, width: f64) -> Paint {
        Paint {
            fill: None,
            stroke: Some((color, 1.0, width)),
            dashed: false,
        }
    }

    /// A fill with opacity `alpha`.
    pub const fn fill(color: Rgb, alpha: f64) -> Paint {
        Paint {
            fill: Some((color, alpha)),
            stroke: None,
            dashed: false,
        }
    }

    /// The same paint with a dashed outline.
    pub const fn dashed(self) -> Paint {
        Paint {
            dashed: true,
            ..self
        }
    }

    /// The same paint with an outline added.
    pub const fn with_stroke(self, color: Rgb, alpha: f64, width: f64) -> Paint {
        Paint {
            stroke: Some((color, alpha, width)),
            ..self
        }
    }
}

/// A shape with its paint and the depth it is sorted by (larger is farther; 2D scenes use the
/// depth as a layer number, drawn from the largest down).
#[derive(Debug, Clone, PartialEq)]
pub struct Drawn {
    pub depth: f64,
    pub shape: Shape,
    pub paint: Paint,
}

impl Drawn {
    /// A straight line.
    pub fn line(depth: f64, from: [f64; 2], to: [f64; 2], color: Rgb, width: f64) -> Drawn {
        Drawn {
            depth,
            shape: Shape::Polyline {
                points: vec![from, to],
            },
            paint: Paint::stroke(color, width),
        }
    }

    /// A text label.
    pub fn text(
        depth: f64,
        at: [f64; 2],
        text: impl Into<String>,
        size: f64,
        color: Rgb,
        align: Align,
    ) -> Drawn {
        Drawn {
            depth,
            shape: Shape::Text {
                at,
                text: text.into(),
                size,
                align,
                bold: true,
            },
            paint: Paint::fill(color, 1.0),
        }
    }

    /// A filled dot.
    pub fn dot(depth: f64, center: [f64; 2], radius: f64, color: Rgb) -> Drawn {
        Drawn {
            depth,
            shape: Shape::Circle { center, radius },
            paint: Paint::fill(color, 1.0),
        }
    }
}

/// Sorts far to near (largest depth first), the painter's algorithm. Equal depths keep their
/// order of creation.
pub fn sort_far_to_near(drawn: &mut [Drawn]) {
    drawn.sort_by(|a, b| b.depth.total_cmp(&a.depth));
}

/// The background colour of every scene (the canvas is dark in both page themes).
pub const BACKGROUND: Rgb = [18, 22, 33];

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

/// A key that sums up the inputs a [`Layer`] is drawn from: equal keys, equal shapes. Feed it
/// every number and choice the layer's shapes depend on ([`LayerKey::with`]); it is FNV-1a over
/// their bits, so `0.0` and `-0.0` differ and NaN equals itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LayerKey(pub u64);

impl Default for LayerKey {
    fn default() -> LayerKey {
        LayerKey(0xcbf2_9ce4_8422_2325)
    }
}

impl LayerKey {
    /// The key with the bits of `value` added to it.
    pub fn with(self, value: f64) -> LayerKey {
        let mut h = self.0;
        for byte in value.to_bits().to_le_bytes() {
            h ^= u64::from(byte);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        LayerKey(h)
    }

    /// The key with every value of `values` added, in order.
    pub fn with_all(self, values: &[f64]) -> LayerKey {
        values.iter().fold(self, |k, v| k.with(*v))
    }
}

/// One layer of a picture: shapes drawn in order over the layers before it.
///
/// A kept layer (`key: Some(k)`) holds what does not change from frame to frame: the renderer
/// keeps its pixels and draws its shapes again only when `k` or the viewport changes, so a
/// scene may leave `drawn` empty when the renderer says it still has the layer (see
/// [`Scene::layers`](crate::scenes::Scene::layers)). A live layer (`key: None`) is drawn every
/// frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer {
    pub key: Option<LayerKey>,
    pub drawn: Vec<Drawn>,
}

impl Layer {
    /// A layer drawn every frame.
    pub fn live(drawn: Vec<Drawn>) -> Layer {
        Layer { key: None, drawn }
    }

    /// A layer kept between frames while `key` stays the same.
    pub fn kept(key: LayerKey, drawn: Vec<Drawn>) -> Layer {
        Layer {
            key: Some(key),
            drawn,
        }
    }
}

/// All the shapes of `layers`, in drawing order (what the picture shows, as one list).
pub fn flatten(layers: Vec<Layer>) -> Vec<Drawn> {
    layers.into_iter().flat_map(|l| l.drawn).collect()
}
