//! The conventions lab: one rotation as each library holds it, and basis changes between
//! coordinate frames.
//!
//! - [`basis_changes`]: the 48 signed axis permutations `M` (each new axis is plus or minus one
//!   old axis). A rotation `q = (w, v)` written in the old frame is `q' = (w, det(M) M v)` in the
//!   new one: `q'` rotates `M u` to `M R u` for every vector `u` ([`change_basis`]). With
//!   `det M = -1` (a handedness flip) the vector part changes sign, because a rotation's axis is
//!   a pseudovector: the same turn looks the other way round in a mirror.
//! - [`lab_rows`]: the rotation as the VGP334 course library, Unity (`Quaternion` and
//!   Unity.Mathematics), Unreal (`FQuat`, `FRotator`), DirectXMath, GLM, Eigen and glTF/three.js
//!   would hold it: the constructor call and the memory order of the four numbers, the Euler
//!   triple in its order and unit, the matrix in its layout, the handedness, and the documentation
//!   each row follows ([`LabRow::source`]); where that documentation is silent or ambiguous, the
//!   row says so ([`LabRow::ambiguity`]).
//!
//! The playground's frame is glTF's: right-handed, +Y up, +Z forward, +X left (README,
//! "Conventions"). Each row's quaternion is the playground's rotation after the basis change to
//! that library's frame. Pure math, no web types.

use glam::{DMat3, DQuat, DVec3};

use crate::euler::{to_euler, EulerOrder};
use crate::matrix::to_rows;
use crate::quaternion::{components, normalize, quaternion};
use crate::rotation::rotation_quaternion;
use crate::MathResult;

/// A signed axis permutation: new axis `r` is `signs[r]` times old axis `axes[r]`, so
/// `(M u)[r] = signs[r] * u[axes[r]]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasisChange {
    /// Which old axis (0 = x, 1 = y, 2 = z) each new axis is.
    pub axes: [usize; 3],
    /// +1 or -1 per new axis.
    pub signs: [f64; 3],
}

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

impl BasisChange {
    /// The identity: the same frame.
    pub const IDENTITY: BasisChange = BasisChange {
        axes: [0, 1, 2],
        signs: [1.0, 1.0, 1.0],
    };

    /// `M u`.
    pub fn apply(&self, u: DVec3) -> DVec3 {
        let u = u.to_array();
        DVec3::new(
            self.signs[0] * u[self.axes[0]],
            self.signs[1] * u[self.axes[1]],
            self.signs[2] * u[self.axes[2]],
        )
    }

    /// `M` as a matrix (column vectors).
    pub fn matrix(&self) -> DMat3 {
        DMat3::from_cols(
            self.apply(DVec3::X),
            self.apply(DVec3::Y),
            self.apply(DVec3::Z),
        )
    }

    /// `det M`: +1 keeps the handedness, -1 flips it.
    pub fn determinant(&self) -> f64 {
        let [a, b, c] = self.axes;
        // The sign of the permutation: +1 for a cyclic order of (0, 1, 2).
        let even = (a, b, c) == (0, 1, 2) || (a, b, c) == (1, 2, 0) || (a, b, c) == (2, 0, 1);
        let parity = if even { 1.0 } else { -1.0 };
        parity * self.signs[0] * self.signs[1] * self.signs[2]
    }

    /// The name as the new axes in terms of the old ones: `"z,-x,y"` (new x is old z, ...).
    pub fn name(&self) -> String {
        (0..3)
            .map(|r| {
                let sign = if self.signs[r] < 0.0 { "-" } else { "" };
                format!("{sign}{}", AXIS_NAMES[self.axes[r]])
            })
            .collect::<Vec<_>>()
            .join(",")
    }

    /// Parses a name such as `"z,-x,y"` or `"-x, y, z"`: three signed axes, each of x, y, z once.
    ///
    /// Errors: anything else, with a message that says what a frame looks like.
    pub fn parse(text: &str) -> Result<BasisChange, String> {
        let bad = || {
            format!(
                "the frame \"{}\" is not three signed axes such as \"z,-x,y\" (new x, new y, new z in the old axes, each of x, y and z once)",
                text.chars().take(40).collect::<String>()
            )
        };
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(bad());
        }
        let mut change = BasisChange::IDENTITY;
        for (r, part) in parts.iter().enumerate() {
            let (sign, letter) = match part.strip_prefix('-') {
                Some(rest) => (-1.0, rest),
                None => (1.0, part.strip_prefix('+').unwrap_or(part)),
            };
            let axis = AXIS_NAMES
                .iter()
                .position(|n| n.eq_ignore_ascii_case(letter))
                .ok_or_else(bad)?;
            change.axes[r] = axis;
            change.signs[r] = sign;
        }
        let mut seen = change.axes;
        seen.sort_unstable();
        if seen != [0, 1, 2] {
            return Err(bad());
        }
        Ok(change)
    }
}

/// All 48 signed axis permutations (6 permutations times 8 sign choices), the identity first.
pub fn basis_changes() -> Vec<BasisChange> {
    const PERMUTATIONS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let mut out = Vec::with_capacity(48);
    for axes in PERMUTATIONS {
        for bits in 0..8 {
            let s = |b: usize| if bits & (1 << b) != 0 { -1.0 } else { 1.0 };
            out.push(BasisChange {
                axes,
                signs: [s(0), s(1), s(2)],
            });
        }
    }
    out
}

/// The rotation `q` (written in the old frame) in the new frame `m`:
/// `q' = (w, det(M) M v)` for `q = (w, v)`.
///
/// `q'` rotates `M u` to `M R u`, for `R` the rotation of `q` and every vector `u`; its norm is
/// that of `q`. Example: flipping z (`"x,y,-z"`, det -1) takes 90 degrees about z,
/// `(cos 45, 0, 0, sin 45)`, to `(cos 45, 0, 0, sin 45)` (the axis is flipped twice), and
/// 90 degrees about x to `(cos 45, -sin 45, 0, 0)`.
pub fn change_basis(q: DQuat, m: &BasisChange) -> DQuat {
    let [w, x, y, z] = components(q);
    let v = m.apply(DVec3::new(x, y, z)) * m.determinant();
    quaternion(w, v.x, v.y, v.z)
}

/// One library's view of a rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct LabRow {
    /// The library: `"Unity (Quaternion)"`.
    pub target: &'static str,
    /// Its frame relative to the playground's, as a [`BasisChange`] name (`"-x,y,z"`).
    pub frame: String,
    /// Right- or left-handed, and which way is up, as the library documents it.
    pub handedness: &'static str,
    /// The quaternion in that frame, in the lecture's order (w, x, y, z).
    pub quaternion: [f64; 4],
    /// The constructor call that builds it, with the numbers in the argument order.
    pub constructor: String,
    /// The four numbers in memory order, named: `"x, y, z, w"`.
    pub memory_order: &'static str,
    /// The four numbers in memory order.
    pub memory: [f64; 4],
    /// The Euler call or property, in its order and unit, with the triple.
    pub euler: String,
    /// The rotation matrix as the library holds it: the 9 entries of the upper 3x3 block in
    /// memory order.
    pub matrix: [f64; 9],
    /// How [`LabRow::matrix`] is laid out: vector convention and memory order.
    pub matrix_layout: &'static str,
    /// The documentation this row follows (a URL, or the lecture).
    pub source: &'static str,
    /// What the documentation leaves open, when it does.
    pub ambiguity: Option<&'static str>,
}

/// How a library builds its quaternion from the four numbers.
#[derive(Clone, Copy)]
enum Order {
    /// Constructor and memory both (w, x, y, z).
    Wxyz,
    /// Constructor and memory both (x, y, z, w).
    Xyzw,
    /// Constructor (w, x, y, z), memory (x, y, z, w): GLM, Eigen.
    WxyzStoredXyzw,
}

/// How a library lays out its matrix.
#[derive(Clone, Copy)]
enum Layout {
    /// Row vectors (`v' = v M`, so `M = R^T`), stored row by row.
    RowVectorsRowMajor,
    /// Column vectors (`v' = M v`, `M = R`), stored column by column.
    ColumnVectorsColumnMajor,
}

/// How a library names Euler angles: its glam order, which argument each glam angle is, unit.
struct Euler {
    order: &'static str,
    /// The library's arguments, as indices into glam's (a, b, c), and their signs.
    arguments: [(usize, f64); 3],
    degrees: bool,
    /// `"Quaternion.Euler(x, y, z)"` with `{}` for the three numbers.
    call: &'static str,
}

struct Spec {
    target: &'static str,
    frame: &'static str,
    handedness: &'static str,
    order: Order,
    constructor: &'static str,
    euler: Option<Euler>,
    layout: Layout,
    source: &'static str,
    ambiguity: Option<&'static str>,
}

const LEFT_Y_UP: &str = "-x,y,z";

fn specs() -> [Spec; 9] {
    [
        Spec {
            target: "VGP334 course library",
            frame: LEFT_Y_UP,
            handedness: "left-handed, +Y up (DirectX style)",
            order: Order::Wxyz,
            constructor: "Math::Quaternion({w}, {x}, {y}, {z})",
            euler: Some(Euler {
                order: "XYZEx",
                arguments: [(0, 1.0), (1, 1.0), (2, 1.0)],
                degrees: false,
                call: "Quaternion::RotationEuler({x, y, z}) = ({}, {}, {}) rad, x first, then y, then z",
            }),
            layout: Layout::RowVectorsRowMajor,
            source: "the lecture (quaternions-lecture.md): q = (s, x, y, z); Matrix4::RotationQuaternion is R_q transposed ('we need to transpose this for our math library')",
            ambiguity: Some("The lecture ties the transpose to handedness ('for right handed system'), gives no frame, no memory order and no Euler function; the frame here is DirectX's, RotationEuler's order is GLM's as in one student library, and the struct's member order is each student's own."),
        },
        Spec {
            target: "Unity (Quaternion)",
            frame: LEFT_Y_UP,
            handedness: "left-handed, +Y up, +Z forward",
            order: Order::Xyzw,
            constructor: "new Quaternion({x}, {y}, {z}, {w})",
            euler: Some(Euler {
                order: "YXZ",
                arguments: [(1, 1.0), (0, 1.0), (2, 1.0)],
                degrees: true,
                call: "Quaternion.Euler({}, {}, {}) degrees (x, y, z; z first, then x, then y)",
            }),
            layout: Layout::ColumnVectorsColumnMajor,
            source: "https://docs.unity3d.com/ScriptReference/Quaternion.Euler.html and https://docs.unity3d.com/ScriptReference/Quaternion-ctor.html",
            ambiguity: Some("eulerAngles reads back in [0, 360); the triple here is in (-180, 180]. The frame change is UnityGLTF's (x negated), not a Unity page."),
        },
        Spec {
            target: "Unity.Mathematics (quaternion)",
            frame: LEFT_Y_UP,
            handedness: "left-handed, +Y up (Unity's)",
            order: Order::Xyzw,
            constructor: "new quaternion({x}, {y}, {z}, {w})",
            euler: Some(Euler {
                order: "YXZ",
                arguments: [(1, 1.0), (0, 1.0), (2, 1.0)],
                degrees: false,
                call: "quaternion.EulerZXY({}, {}, {}) rad (x, y, z; z first, then x, then y)",
            }),
            layout: Layout::ColumnVectorsColumnMajor,
            source: "https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.quaternion.EulerZXY.html",
            ambiguity: Some("The page says the angles are clockwise looking along the axis towards the origin; in a left-handed frame that is the same turn as counter-clockwise in a right-handed one."),
        },
        Spec {
            target: "Unreal (FQuat)",
            frame: "z,-x,y",
            handedness: "left-handed, +Z up, +X forward, +Y right",
            order: Order::Xyzw,
            constructor: "FQuat({x}, {y}, {z}, {w})",
            euler: None,
            layout: Layout::RowVectorsRowMajor,
            source: "https://dev.epicgames.com/documentation/en-us/unreal-engine/API/Runtime/Core/TRotator",
            ambiguity: Some("Unreal's GLTF importer documents only 'glTF right-handed Y-up to left-handed Z-up'; the axis mapping (x forward = glTF z, y right = glTF -x, z up = glTF y) is ours."),
        },
        Spec {
            target: "Unreal (FRotator)",
            frame: "z,-x,y",
            handedness: "left-handed, +Z up; Yaw left-handed, Pitch and Roll right-handed",
            order: Order::Xyzw,
            constructor: "FRotator(Pitch, Yaw, Roll).Quaternion() = FQuat({x}, {y}, {z}, {w})",
            euler: Some(Euler {
                order: "ZYX",
                arguments: [(1, -1.0), (0, 1.0), (2, -1.0)],
                degrees: true,
                call: "FRotator({}, {}, {}) degrees (Pitch, Yaw, Roll; Yaw first, then Pitch, then Roll, intrinsic)",
            }),
            layout: Layout::RowVectorsRowMajor,
            source: "https://dev.epicgames.com/documentation/en-us/unreal-engine/API/Runtime/Core/TRotator",
            ambiguity: Some("The TRotator page: 'UE Quat always considers a positive angle to be a left-handed rotation, whereas Rotator treats yaw as left-handed but pitch and roll as right-handed', so Pitch and Roll carry the opposite sign of the quaternion's angles."),
        },
        Spec {
            target: "DirectXMath (XMVECTOR)",
            frame: LEFT_Y_UP,
            handedness: "left-handed by convention, +Y up",
            order: Order::Xyzw,
            constructor: "XMVectorSet({x}, {y}, {z}, {w})",
            euler: Some(Euler {
                order: "YXZ",
                arguments: [(1, 1.0), (0, 1.0), (2, 1.0)],
                degrees: false,
                call: "XMQuaternionRotationRollPitchYaw({}, {}, {}) rad (Pitch, Yaw, Roll; roll first, then pitch, then yaw)",
            }),
            layout: Layout::RowVectorsRowMajor,
            source: "https://learn.microsoft.com/en-us/windows/win32/api/directxmath/nf-directxmath-xmquaternionrotationrollpitchyaw",
            ambiguity: Some("DirectXMath itself has LH and RH variants of its view and projection functions; only the RollPitchYaw page says 'This is a left-handed coordinate system'."),
        },
        Spec {
            target: "GLM (glm::quat)",
            frame: "x,y,z",
            handedness: "right-handed (OpenGL's), unless GLM_FORCE_LEFT_HANDED",
            order: Order::WxyzStoredXyzw,
            constructor: "glm::quat({w}, {x}, {y}, {z})",
            euler: Some(Euler {
                order: "XYZEx",
                arguments: [(0, 1.0), (1, 1.0), (2, 1.0)],
                degrees: false,
                call: "glm::quat(glm::vec3({}, {}, {})) rad (pitch x, yaw y, roll z; x first, then y, then z); glm::eulerAngles reads it back",
            }),
            layout: Layout::ColumnVectorsColumnMajor,
            source: "https://github.com/g-truc/glm/issues/916 (constructor w first, storage x, y, z, w) and https://github.com/g-truc/glm/issues/1444",
            ambiguity: Some("GLM_FORCE_QUAT_DATA_WXYZ stores w first; GLM_FORCE_QUAT_DATA_XYZW changes only the constructor's order despite its name (glm#1444). The Euler order is from GLM's quat(vec3) source, checked by tests/cpp/run.sh against GLM itself."),
        },
        Spec {
            target: "Eigen (Quaterniond)",
            frame: "x,y,z",
            handedness: "right-handed",
            order: Order::WxyzStoredXyzw,
            constructor: "Eigen::Quaterniond({w}, {x}, {y}, {z})",
            euler: Some(Euler {
                order: "ZYX",
                arguments: [(0, 1.0), (1, 1.0), (2, 1.0)],
                degrees: false,
                call: "q.toRotationMatrix().eulerAngles(2, 1, 0) = ({}, {}, {}) rad (about z, y, x; R = Rz Ry Rx)",
            }),
            layout: Layout::ColumnVectorsColumnMajor,
            source: "https://eigen.tuxfamily.org/dox/classEigen_1_1Quaternion.html ('the real w coefficient first, while internally the coefficients are stored in the following order: [x, y, z, w]')",
            ambiguity: Some("eulerAngles returns its first angle in [0, pi], so Eigen may print the other triple of the same rotation; the triple here has the middle angle in [-90, 90] degrees."),
        },
        Spec {
            target: "glTF 2.0 / three.js",
            frame: "x,y,z",
            handedness: "right-handed, +Y up, +Z forward (the playground's frame)",
            order: Order::Xyzw,
            constructor: "\"rotation\": [{x}, {y}, {z}, {w}]  /  new THREE.Quaternion({x}, {y}, {z}, {w})",
            euler: Some(Euler {
                order: "XYZ",
                arguments: [(0, 1.0), (1, 1.0), (2, 1.0)],
                degrees: false,
                call: "new THREE.Euler({}, {}, {}, 'XYZ') rad (intrinsic: x, then the new y, then the new z); glTF has no Euler angles",
            }),
            layout: Layout::ColumnVectorsColumnMajor,
            source: "https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html (node rotation (x, y, z, w), matrices column-major) and https://threejs.org/docs/#api/en/math/Euler",
            ambiguity: None,
        },
    ]
}

fn fill(template: &str, q: [f64; 4], digits: usize) -> String {
    let n = |v: f64| crate::decimal::fixed(v + 0.0, digits);
    template
        .replace("{w}", &n(q[0]))
        .replace("{x}", &n(q[1]))
        .replace("{y}", &n(q[2]))
        .replace("{z}", &n(q[3]))
}

fn fill_three(template: &str, values: [f64; 3], digits: usize) -> String {
    let mut out = template.to_string();
    for v in values {
        out = out.replacen("{}", &crate::decimal::fixed(v + 0.0, digits), 1);
    }
    out
}

/// Every library's view of the rotation `q` (in the playground's frame), numbers printed with
/// `digits` decimals in the constructor and Euler texts.
///
/// Errors: `q = 0` gives [`crate::MathError::ZeroQuaternion`].
pub fn lab_rows(q: DQuat, digits: usize) -> MathResult<Vec<LabRow>> {
    let q = normalize(q)?;
    let digits = digits.min(12);
    let mut rows = Vec::new();
    for spec in specs() {
        let frame = BasisChange::parse(spec.frame).unwrap_or(BasisChange::IDENTITY);
        let local = change_basis(q, &frame);
        let c = components(local);
        let [w, x, y, z] = c;
        let (memory_order, memory) = match spec.order {
            Order::Wxyz => ("w, x, y, z", [w, x, y, z]),
            Order::Xyzw | Order::WxyzStoredXyzw => ("x, y, z, w", [x, y, z, w]),
        };
        let r = to_rows(rotation_quaternion(local)?);
        let (matrix_layout, matrix) = match spec.layout {
            // Row vectors hold R^T; stored row by row, memory is R^T's rows = R's columns.
            Layout::RowVectorsRowMajor => (
                "row vectors (v' = v M, M = R^T), stored row by row: memory = the columns of R",
                [r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]],
            ),
            Layout::ColumnVectorsColumnMajor => (
                "column vectors (v' = M v, M = R), stored column by column: memory = the columns of R",
                [r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]],
            ),
        };
        let euler = match &spec.euler {
            Some(e) => {
                let order = EulerOrder::parse(e.order)?;
                let angles = to_euler(local, order)?.angles;
                let scale = if e.degrees {
                    180.0 / std::f64::consts::PI
                } else {
                    1.0
                };
                let values = e.arguments.map(|(i, sign)| sign * angles[i] * scale);
                fill_three(e.call, values, digits)
            }
            None => "none: FQuat has no Euler constructor; see FRotator".to_string(),
        };
        rows.push(LabRow {
            target: spec.target,
            frame: frame.name(),
            handedness: spec.handedness,
            quaternion: c,
            constructor: fill(spec.constructor, c, digits),
            memory_order,
            memory,
            euler,
            matrix,
            matrix_layout,
            source: spec.source,
            ambiguity: spec.ambiguity,
        });
    }
    Ok(rows)
}
