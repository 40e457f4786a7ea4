//! The shader writer: HLSL (row vectors, `mul(v, M)`, as the course library) or GLSL (column
//! vectors, `m[col][row]`, as GLM): the expected values as a function that returns the number
//! of the first failing case (0 when all pass) and one that counts the failures. A shader
//! cannot print, so the file lists every case's number, name and formula in a comment.
//! The Euler cases are left out (shaders rarely build quaternions from Euler angles).

use super::cases::{Case, Expected, Operation};
use super::{literal, Header};

/// Which shading language.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Dialect {
    Hlsl,
    Glsl,
}

/// GPUs' sin, cos and sqrt are less exact than a CPU's float ones: every case's tolerance is
/// multiplied by this.
const GPU_FACTOR: f64 = 10.0;

fn adapter(dialect: Dialect) -> &'static str {
    match dialect {
        Dialect::Hlsl => {
            r#"// ============================ ADAPTER: edit this section ============================
// The cases call only these functions. Make each call yours (the names on the right are
// placeholders for your own functions); leave the qp_ names and signatures alone.
// Quaternions are float4 in (x, y, z, w) order here, the usual shader layout; if yours hold
// (w, x, y, z), change qp_make_quat and the four readers. Matrices: float4x4 for row vectors
// (v' = mul(v, M)), so RotationQuaternion is R_q transposed; m[row][col].
float4 qp_make_quat(float w, float x, float y, float z) { return float4(x, y, z, w); }
float qp_w(float4 q) { return q.w; }
float qp_x(float4 q) { return q.x; }
float qp_y(float4 q) { return q.y; }
float qp_z(float4 q) { return q.z; }
float4 qp_product(float4 p, float4 q) { return QuatMultiply(p, q); }        // the Hamilton product pq
float4 qp_conjugate(float4 q) { return QuatConjugate(q); }
float4 qp_inverse(float4 q) { return QuatInverse(q); }                      // q* / |q|^2
float qp_norm(float4 q) { return length(q); }
float4 qp_rotation_axis(float3 axis, float radians) { return QuatRotationAxis(axis, radians); }
float4x4 qp_rotation_quaternion(float4 q) { return MatrixRotationQuaternion(q); }
float qp_entry(float4x4 m, int row, int col) { return m[row][col]; }
float3 qp_rotate(float4 q, float3 v) { return mul(float4(v, 0.0), qp_rotation_quaternion(q)).xyz; }
float4 qp_slerp(float4 q0, float4 q1, float t) { return QuatSlerp(q0, q1, t); }
// ============================ end of the adapter ============================
"#
        }
        Dialect::Glsl => {
            r#"// ============================ ADAPTER: edit this section ============================
// The cases call only these functions. Make each call yours (the names on the right are
// placeholders for your own functions); leave the qp_ names and signatures alone.
// Quaternions are vec4 in (x, y, z, w) order here, as GLM stores them; if yours hold
// (w, x, y, z), change qp_make_quat and the four readers. Matrices: mat4 for column vectors
// (v' = M * v), column-major, so the entry in row r, column c is m[c][r].
vec4 qp_make_quat(float w, float x, float y, float z) { return vec4(x, y, z, w); }
float qp_w(vec4 q) { return q.w; }
float qp_x(vec4 q) { return q.x; }
float qp_y(vec4 q) { return q.y; }
float qp_z(vec4 q) { return q.z; }
vec4 qp_product(vec4 p, vec4 q) { return quat_mul(p, q); }                  // the Hamilton product pq
vec4 qp_conjugate(vec4 q) { return quat_conjugate(q); }
vec4 qp_inverse(vec4 q) { return quat_inverse(q); }                         // q* / |q|^2
float qp_norm(vec4 q) { return length(q); }
vec4 qp_rotation_axis(vec3 axis, float radians) { return quat_angle_axis(radians, axis); }
mat4 qp_rotation_quaternion(vec4 q) { return quat_to_mat4(q); }
float qp_entry(mat4 m, int row, int col) { return m[col][row]; }
vec3 qp_rotate(vec4 q, vec3 v) { return (qp_rotation_quaternion(q) * vec4(v, 0.0)).xyz; }
vec4 qp_slerp(vec4 q0, vec4 q1, float t) { return quat_slerp(q0, q1, t); }
// ============================ end of the adapter ============================
"#
        }
    }
}

fn checks(dialect: Dialect) -> String {
    let (q, v3, m4) = match dialect {
        Dialect::Hlsl => ("float4", "float3", "float4x4"),
        Dialect::Glsl => ("vec4", "vec3", "mat4"),
    };
    format!(
        r#"
// ---- The comparisons (no need to edit below this line) ----
bool qp_quat_close({q} got, float w, float x, float y, float z, float tolerance, bool either_sign) {{
    {q} d = abs({q}(qp_w(got) - w, qp_x(got) - x, qp_y(got) - y, qp_z(got) - z));
    {q} e = abs({q}(qp_w(got) + w, qp_x(got) + x, qp_y(got) + y, qp_z(got) + z));
    bool same = max(max(d.x, d.y), max(d.z, d.w)) <= tolerance;
    bool negated = max(max(e.x, e.y), max(e.z, e.w)) <= tolerance;
    return same || (either_sign && negated);
}}

bool qp_vec3_close({v3} got, float x, float y, float z, float tolerance) {{
    {v3} d = abs(got - {v3}(x, y, z));
    return max(d.x, max(d.y, d.z)) <= tolerance;
}}

bool qp_scalar_close(float got, float want, float tolerance) {{
    return abs(got - want) <= tolerance;
}}

// want: rows r0..r3 of the matrix as the library holds it (entry (row, col)).
bool qp_mat4_close({m4} m, {q} r0, {q} r1, {q} r2, {q} r3, float tolerance) {{
    float worst = 0.0;
    for (int c = 0; c < 4; c++) {{
        worst = max(worst, abs(qp_entry(m, 0, c) - r0[c]));
        worst = max(worst, abs(qp_entry(m, 1, c) - r1[c]));
        worst = max(worst, abs(qp_entry(m, 2, c) - r2[c]));
        worst = max(worst, abs(qp_entry(m, 3, c) - r3[c]));
    }}
    return worst <= tolerance;
}}
"#
    )
}

fn call(operation: &Operation, dialect: Dialect) -> Option<String> {
    let v3 = match dialect {
        Dialect::Hlsl => "float3",
        Dialect::Glsl => "vec3",
    };
    let quat = |q: &[f64; 4]| {
        format!(
            "qp_make_quat({}, {}, {}, {})",
            literal(q[0]),
            literal(q[1]),
            literal(q[2]),
            literal(q[3])
        )
    };
    let vec = |v: &[f64; 3]| {
        format!(
            "{v3}({}, {}, {})",
            literal(v[0]),
            literal(v[1]),
            literal(v[2])
        )
    };
    Some(match operation {
        Operation::Product { p, q } => format!("qp_product({}, {})", quat(p), quat(q)),
        Operation::Conjugate { q } => format!("qp_conjugate({})", quat(q)),
        Operation::Inverse { q } => format!("qp_inverse({})", quat(q)),
        Operation::Norm { q } => format!("qp_norm({})", quat(q)),
        Operation::RotationAxis { axis, angle } => {
            format!("qp_rotation_axis({}, {})", vec(axis), literal(*angle))
        }
        Operation::RotationQuaternion { q } => format!("qp_rotation_quaternion({})", quat(q)),
        Operation::Rotate { q, v } => format!("qp_rotate({}, {})", quat(q), vec(v)),
        Operation::Slerp { q0, q1, t } => {
            format!("qp_slerp({}, {}, {})", quat(q0), quat(q1), literal(*t))
        }
        Operation::FromEuler { .. } => return None,
    })
}

fn condition(case: &Case, dialect: Dialect) -> Option<String> {
    let got = call(&case.operation, dialect)?;
    let tol = literal(case.tolerance * GPU_FACTOR);
    let q = match dialect {
        Dialect::Hlsl => "float4",
        Dialect::Glsl => "vec4",
    };
    Some(match &case.expected {
        Expected::Quaternion { value, either_sign } => format!(
            "qp_quat_close({got}, {}, {}, {}, {}, {tol}, {either_sign})",
            literal(value[0]),
            literal(value[1]),
            literal(value[2]),
            literal(value[3])
        ),
        Expected::Vector(v) => format!(
            "qp_vec3_close({got}, {}, {}, {}, {tol})",
            literal(v[0]),
            literal(v[1]),
            literal(v[2])
        ),
        Expected::Scalar(s) => format!("qp_scalar_close({got}, {}, {tol})", literal(*s)),
        Expected::Matrix(rows) => {
            let rows: Vec<String> = rows
                .iter()
                .map(|r| {
                    format!(
                        "{q}({})",
                        r.iter().map(|v| literal(*v)).collect::<Vec<_>>().join(", ")
                    )
                })
                .collect();
            format!(
                "qp_mat4_close({got},\n            {}, {tol})",
                rows.join(",\n            ")
            )
        }
    })
}

/// The whole shader file.
pub(crate) fn write(header: &Header, cases: &[Case], dialect: Dialect) -> String {
    let kept: Vec<(usize, &Case, String)> = cases
        .iter()
        .filter_map(|c| condition(c, dialect).map(|cond| (c, cond)))
        .enumerate()
        .map(|(n, (c, cond))| (n + 1, c, cond))
        .collect();
    let mut out = String::new();
    for line in header.provenance(kept.len()) {
        out.push_str(&format!("// {line}\n"));
    }
    out.push_str(&format!(
        "// Shader tolerances are the listed ones times {} (GPU sin, cos and sqrt are less exact).\n",
        crate::decimal::display(GPU_FACTOR)
    ));
    out.push_str("// Call qp_first_failed_case() (0 when every case passes) or qp_failed_cases() from a test\n// shader and write the number to a pixel or a buffer. The cases, by number:\n");
    for (n, case, _) in &kept {
        out.push_str(&format!(
            "//   {n:2} {}: {}\n//      checks {}\n",
            case.id, case.title, case.formula
        ));
    }
    out.push('\n');
    out.push_str(adapter(dialect));
    out.push_str(&checks(dialect));
    out.push_str("\nint qp_first_failed_case() {\n");
    for (n, case, cond) in &kept {
        out.push_str(&format!("    if (!{cond}) return {n};  // {}\n", case.id));
    }
    out.push_str("    return 0;\n}\n\nint qp_failed_cases() {\n    int failed = 0;\n");
    for (_, case, cond) in &kept {
        out.push_str(&format!("    if (!{cond}) failed += 1;  // {}\n", case.id));
    }
    out.push_str("    return failed;\n}\n");
    out
}
