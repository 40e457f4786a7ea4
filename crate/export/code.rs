//! The code beside the math: the lecture's functions (`RotationAxis`, `RotationQuaternion`, the
//! Hamilton product, slerp with its dot-product check) as they would be written in a target
//! library's language and convention, a call with live values and its result in that
//! library's order, and the core's own Rust source of the same function.

use glam::{DQuat, DVec3};

use crate::interpolation::{slerp, Path};
use crate::matrix::to_rows;
use crate::quaternion::{components, hamilton_product};
use crate::rotation::{rotation_axis, rotation_quaternion};

use super::ExportError;

/// The functions with a code view.
pub const CODE_FUNCTIONS: [&str; 4] = [
    "rotation-axis",
    "rotation-quaternion",
    "hamilton-product",
    "slerp",
];
/// The targets with a code view.
pub const CODE_TARGETS: [&str; 4] = ["vgp334", "glm", "unity", "hlsl"];

/// The inputs of a code view's live call (each function reads the ones it needs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CodeInputs {
    /// The rotation axis (any nonzero length) and angle in radians, for `rotation-axis`.
    pub axis: DVec3,
    pub angle: f64,
    /// `p`, `q` for the product (and `q` for `rotation-quaternion`, `q0 = p`, `q1 = q` for slerp).
    pub p: DQuat,
    pub q: DQuat,
    /// The slerp parameter.
    pub t: f64,
}

/// A code view.
#[derive(Debug, Clone, PartialEq)]
pub struct CodeView {
    /// The function in the target's language and convention.
    pub code: &'static str,
    /// The call with the live values, in the target's syntax.
    pub call: String,
    /// What it returns, in the target's order or layout.
    pub result: String,
    /// The core's Rust source of the same function (doc comment and body).
    pub rust: String,
    /// Where that source is: `crate/rotation.rs`.
    pub rust_path: &'static str,
}

const ROTATION_RS: &str = include_str!("../rotation.rs");
const QUATERNION_RS: &str = include_str!("../quaternion.rs");
const INTERPOLATION_RS: &str = include_str!("../interpolation.rs");

/// The doc comment and the body of `pub fn name(` in `source`: from the first `///` line of the
/// comment above it to the first line that is just `}`.
pub fn rust_function(source: &str, name: &str) -> Option<String> {
    let lines: Vec<&str> = source.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.starts_with(&format!("pub fn {name}(")))?;
    let mut first = start;
    while first > 0 && lines[first - 1].starts_with("///") {
        first -= 1;
    }
    let end = (start..lines.len()).find(|&i| lines[i] == "}")?;
    Some(lines[first..=end].join("\n"))
}

fn code(function: &str, target: &str) -> &'static str {
    match (function, target) {
        ("rotation-axis", "vgp334") => "// q_w = cos(theta/2), q_xyz = v sin(theta/2); v a unit axis, theta in radians\nQuaternion Quaternion::RotationAxis(const Vector3& axis, float rad)\n{\n    const Vector3 v = Normalize(axis);\n    const float s = sinf(rad * 0.5f);\n    return Quaternion(cosf(rad * 0.5f), v.x * s, v.y * s, v.z * s);  // (w, x, y, z)\n}",
        ("rotation-axis", "glm") => "// glm::angleAxis(angle, axis): radians, angle first; the axis must be unit length\nglm::quat q = glm::angleAxis(angle, glm::normalize(axis));\n// the same by hand: glm::quat(w, x, y, z) takes w first (and stores it last)\nfloat s = sin(angle * 0.5f);\nglm::quat r(cos(angle * 0.5f), axis.x * s, axis.y * s, axis.z * s);",
        ("rotation-axis", "unity") => "// Quaternion.AngleAxis(angle, axis): DEGREES; new Quaternion(x, y, z, w) takes w last\nQuaternion q = Quaternion.AngleAxis(radians * Mathf.Rad2Deg, axis);\n// the same by hand\nVector3 v = axis.normalized;\nfloat s = Mathf.Sin(radians * 0.5f);\nQuaternion r = new Quaternion(v.x * s, v.y * s, v.z * s, Mathf.Cos(radians * 0.5f));",
        ("rotation-axis", "hlsl") => "// float4 quaternion as (x, y, z, w)\nfloat4 QuatRotationAxis(float3 axis, float radians)\n{\n    float s, c;\n    sincos(radians * 0.5, s, c);\n    return float4(normalize(axis) * s, c);\n}",
        ("rotation-quaternion", "vgp334") => "// Row vectors (v' = v M): the transpose of the lecture's R_q, row by row\nMatrix4 Matrix4::RotationQuaternion(const Quaternion& q)\n{\n    const float w = q.w, x = q.x, y = q.y, z = q.z;\n    return {\n        1 - 2*y*y - 2*z*z, 2*x*y + 2*w*z,     2*x*z - 2*w*y,     0,\n        2*x*y - 2*w*z,     1 - 2*x*x - 2*z*z, 2*y*z + 2*w*x,     0,\n        2*x*z + 2*w*y,     2*y*z - 2*w*x,     1 - 2*x*x - 2*y*y, 0,\n        0, 0, 0, 1 };\n}",
        ("rotation-quaternion", "glm") => "// Column vectors (v' = M v): R_q itself; GLM is column-major, m[col][row]\nglm::mat4 m = glm::mat4_cast(q);\n// m[0] is R_q's first column: (1 - 2y^2 - 2z^2, 2xy + 2wz, 2xz - 2wy)",
        ("rotation-quaternion", "unity") => "// Column vectors (v' = M v): R_q itself; m[row, col]\nMatrix4x4 m = Matrix4x4.Rotate(q);\n// m.m01 = 2xy - 2wz, m.m10 = 2xy + 2wz",
        ("rotation-quaternion", "hlsl") => "// Row vectors, mul(v, M): the transpose of R_q; q = (x, y, z, w)\nfloat4x4 MatrixRotationQuaternion(float4 q)\n{\n    float x = q.x, y = q.y, z = q.z, w = q.w;\n    return float4x4(1 - 2*y*y - 2*z*z, 2*x*y + 2*w*z,     2*x*z - 2*w*y,     0,\n                    2*x*y - 2*w*z,     1 - 2*x*x - 2*z*z, 2*y*z + 2*w*x,     0,\n                    2*x*z + 2*w*y,     2*y*z - 2*w*x,     1 - 2*x*x - 2*y*y, 0,\n                    0, 0, 0, 1);\n}",
        ("hamilton-product", "vgp334") => "// (5.10): pq; as rotations pq applies q first\nQuaternion operator*(const Quaternion& p, const Quaternion& q)\n{\n    return Quaternion(p.w*q.w - p.x*q.x - p.y*q.y - p.z*q.z,\n                      p.w*q.x + p.x*q.w + p.y*q.z - p.z*q.y,\n                      p.w*q.y - p.x*q.z + p.y*q.w + p.z*q.x,\n                      p.w*q.z + p.x*q.y - p.y*q.x + p.z*q.w);\n}",
        ("hamilton-product", "glm") => "// glm's operator* is the Hamilton product pq (q applied first)\nglm::quat pq = p * q;",
        ("hamilton-product", "unity") => "// Unity's operator* is the Hamilton product pq (q applied first)\nQuaternion pq = p * q;",
        ("hamilton-product", "hlsl") => "// q = (x, y, z, w): pq = (p.w q.v + q.w p.v + p.v x q.v, p.w q.w - p.v . q.v)\nfloat4 QuatMultiply(float4 p, float4 q)\n{\n    return float4(p.w * q.xyz + q.w * p.xyz + cross(p.xyz, q.xyz),\n                  p.w * q.w - dot(p.xyz, q.xyz));\n}",
        ("slerp", "vgp334") => "Quaternion Slerp(const Quaternion& q0, const Quaternion& q1, float t)\n{\n    Quaternion p1 = q1;\n    float d = Dot(q0, q1);\n    if (d < 0.0f) { p1 = -q1; d = -d; }       // the direction check: the short way\n    if (d > 0.9995f) return Normalize(q0 + t * (p1 - q0));  // nearly equal: nlerp\n    const float omega = acosf(d);\n    const float s = sinf(omega);\n    return (sinf((1 - t) * omega) / s) * q0 + (sinf(t * omega) / s) * p1;\n}",
        ("slerp", "glm") => "// glm::slerp negates one end when dot < 0 (the short way); glm::mix does not\nglm::quat r = glm::slerp(q0, q1, t);",
        ("slerp", "unity") => "// Quaternion.Slerp takes the short way and clamps t to [0, 1]; SlerpUnclamped does not clamp\nQuaternion r = Quaternion.Slerp(q0, q1, t);",
        ("slerp", "hlsl") => "float4 QuatSlerp(float4 q0, float4 q1, float t)\n{\n    float d = dot(q0, q1);\n    if (d < 0) { q1 = -q1; d = -d; }          // the direction check: the short way\n    if (d > 0.9995) return normalize(lerp(q0, q1, t));\n    float omega = acos(d);\n    return (sin((1 - t) * omega) * q0 + sin(t * omega) * q1) / sin(omega);\n}",
        _ => "",
    }
}

fn n(v: f64) -> String {
    crate::decimal::fixed(v + 0.0, 4)
}

/// A quaternion in the target's order: `(w, x, y, z)` for the course library and GLM's
/// constructor, `(x, y, z, w)` for Unity and shaders.
fn quat_text(q: DQuat, target: &str) -> String {
    let [w, x, y, z] = components(q);
    match target {
        "vgp334" => format!("Quaternion({}, {}, {}, {})", n(w), n(x), n(y), n(z)),
        "glm" => format!("glm::quat({}, {}, {}, {})", n(w), n(x), n(y), n(z)),
        "unity" => format!("new Quaternion({}, {}, {}, {})", n(x), n(y), n(z), n(w)),
        _ => format!("float4({}, {}, {}, {})", n(x), n(y), n(z), n(w)),
    }
}

/// The code view of `function` for `target`, with `inputs` as the live values.
///
/// Errors: a function or target not in [`CODE_FUNCTIONS`] / [`CODE_TARGETS`], named in the
/// message; a zero axis or quaternion, as the core's error.
pub fn code_view(
    function: &str,
    target: &str,
    inputs: &CodeInputs,
) -> Result<CodeView, ExportError> {
    let unknown = |field: &str, given: &str, choices: &[&str]| ExportError::UnknownCode {
        message: format!(
            "unknown {field} \"{}\" for codeBeside: use one of {}",
            given.chars().take(40).collect::<String>(),
            choices
                .iter()
                .map(|c| format!("\"{c}\""))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    if !CODE_FUNCTIONS.contains(&function) {
        return Err(unknown("function", function, &CODE_FUNCTIONS));
    }
    if !CODE_TARGETS.contains(&target) {
        return Err(unknown("target", target, &CODE_TARGETS));
    }
    let qt = |q: DQuat| quat_text(q, target);
    let (call, result, rust, rust_path) = match function {
        "rotation-axis" => {
            let r = rotation_axis(inputs.axis, inputs.angle)?;
            let a = inputs.axis;
            let (ax, ay, az) = (n(a.x), n(a.y), n(a.z));
            let angle = n(inputs.angle);
            let call = match target {
                "vgp334" => format!("Quaternion::RotationAxis({{{ax}, {ay}, {az}}}, {angle})"),
                "glm" => {
                    format!("glm::angleAxis({angle}f, glm::normalize(glm::vec3({ax}, {ay}, {az})))")
                }
                "unity" => format!(
                    "Quaternion.AngleAxis({}f, new Vector3({ax}, {ay}, {az}))",
                    n(inputs.angle.to_degrees())
                ),
                _ => format!("QuatRotationAxis(float3({ax}, {ay}, {az}), {angle})"),
            };
            (
                call,
                qt(r),
                rust_function(ROTATION_RS, "rotation_axis"),
                "crate/rotation.rs",
            )
        }
        "rotation-quaternion" => {
            let m = rotation_quaternion(inputs.q)?;
            let rows = to_rows(m);
            // Row-vector targets hold R^T: their printed rows are R's columns.
            let row_vectors = matches!(target, "vgp334" | "hlsl");
            let shown: Vec<String> = (0..3)
                .map(|i| {
                    let v: Vec<String> = (0..3)
                        .map(|j| n(if row_vectors { rows[j][i] } else { rows[i][j] }))
                        .collect();
                    v.join(" ")
                })
                .collect();
            let layout = if row_vectors {
                "rows of R_q transposed"
            } else {
                "rows of R_q"
            };
            let call = match target {
                "vgp334" => format!("Matrix4::RotationQuaternion({})", qt(inputs.q)),
                "glm" => format!("glm::mat4_cast({})", qt(inputs.q)),
                "unity" => format!("Matrix4x4.Rotate({})", qt(inputs.q)),
                _ => format!("MatrixRotationQuaternion({})", qt(inputs.q)),
            };
            (
                call,
                format!("{layout}: [{}]", shown.join("; ")),
                rust_function(ROTATION_RS, "rotation_quaternion"),
                "crate/rotation.rs",
            )
        }
        "hamilton-product" => {
            let r = hamilton_product(inputs.p, inputs.q);
            let call = match target {
                "hlsl" => format!("QuatMultiply({}, {})", qt(inputs.p), qt(inputs.q)),
                _ => format!("{} * {}", qt(inputs.p), qt(inputs.q)),
            };
            (
                call,
                qt(r),
                rust_function(QUATERNION_RS, "hamilton_product"),
                "crate/quaternion.rs",
            )
        }
        _ => {
            let r = slerp(inputs.p, inputs.q, inputs.t, Path::Shortest)?;
            let t = n(inputs.t);
            let call = match target {
                "vgp334" => format!("Slerp({}, {}, {t})", qt(inputs.p), qt(inputs.q)),
                "glm" => format!("glm::slerp({}, {}, {t}f)", qt(inputs.p), qt(inputs.q)),
                "unity" => format!("Quaternion.Slerp({}, {}, {t}f)", qt(inputs.p), qt(inputs.q)),
                _ => format!("QuatSlerp({}, {}, {t})", qt(inputs.p), qt(inputs.q)),
            };
            (
                call,
                qt(r),
                rust_function(INTERPOLATION_RS, "slerp"),
                "crate/interpolation.rs",
            )
        }
    };
    Ok(CodeView {
        code: code(function, target),
        call,
        result,
        rust: rust.unwrap_or_default(),
        rust_path,
    })
}
