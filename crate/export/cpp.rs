//! The C++ writer: doctest, Catch2 (v2 or v3) or GoogleTest, for the VGP334 course library or
//! for GLM. The adapter section at the top is the only part a student edits.

use super::cases::{Case, Expected, Operation};
use super::{literal, Header};

fn adapter(convention: &str) -> &'static str {
    if convention == "glm" {
        GLM_ADAPTER
    } else {
        VGP334_ADAPTER
    }
}

const VGP334_ADAPTER: &str = r#"// ============================ ADAPTER: edit this section ============================
// The tests reach your library only through the functions below. Change the header, the type
// names and the bodies so each function calls yours; leave the names and the signatures alone.
// They take and return double; your library may use float (the tolerances allow for it).
//   make_quat(w, x, y, z)      build your quaternion from (w, x, y, z), the lecture's order
//   qw, qx, qy, qz             read its four components back
//   make_vec3, vx, vy, vz      the same for your Vector3
//   entry(m, row, col)         your Matrix4's entry in row `row`, column `col` (_11 is (0, 0))
//   product(p, q)              the Hamilton product pq (operator* in most course libraries)
//   conjugate, inverse, norm   q*, q^-1 = q* / |q|^2, |q|
//   rotation_axis(axis, rad)   Quaternion::RotationAxis (axis: a unit vector, angle: radians)
//   rotation_quaternion(q)     Matrix4::RotationQuaternion (row vectors: R_q transposed)
//   rotate(q, v)               v rotated by q (here: v times RotationQuaternion(q), as the
//                              course library transforms a row vector)
//   slerp(q0, q1, t)           your Slerp
//   from_euler(x, y, z)        Quaternion::RotationEuler((x, y, z)) in radians; define
//                              QP_NO_EULER before this point if your library has none
// Build: g++ -std=c++17 -I<your include dir> this_file.cpp <your library sources> && ./a.out
// The doctest main is in this file; define QP_NO_TEST_MAIN if your project already has one.
#ifndef QP_LIBRARY_HEADER
#define QP_LIBRARY_HEADER "EngineMath.h"  // your math library's header
#endif
#include QP_LIBRARY_HEADER

namespace qp_adapter {
using Quat = Math::Quaternion;
using Vec3 = Math::Vector3;
using Mat4 = Math::Matrix4;

inline Quat make_quat(double w, double x, double y, double z) { return Quat(float(w), float(x), float(y), float(z)); }
inline double qw(const Quat& q) { return q.w; }
inline double qx(const Quat& q) { return q.x; }
inline double qy(const Quat& q) { return q.y; }
inline double qz(const Quat& q) { return q.z; }
inline Vec3 make_vec3(double x, double y, double z) { return Vec3(float(x), float(y), float(z)); }
inline double vx(const Vec3& v) { return v.x; }
inline double vy(const Vec3& v) { return v.y; }
inline double vz(const Vec3& v) { return v.z; }
inline double entry(const Mat4& m, int row, int col) {
    const float e[16] = {m._11, m._12, m._13, m._14, m._21, m._22, m._23, m._24,
                         m._31, m._32, m._33, m._34, m._41, m._42, m._43, m._44};
    return e[4 * row + col];
}
inline Quat product(const Quat& p, const Quat& q) { return p * q; }
inline Quat conjugate(const Quat& q) { return Math::Conjugate(q); }
inline Quat inverse(const Quat& q) { return Math::Inverse(q); }
inline double norm(const Quat& q) { return Math::Magnitude(q); }
inline Quat rotation_axis(const Vec3& axis, double angle) { return Quat::RotationAxis(axis, float(angle)); }
inline Mat4 rotation_quaternion(const Quat& q) { return Mat4::RotationQuaternion(q); }
inline Vec3 rotate(const Quat& q, const Vec3& v) { return Math::TransformNormal(v, Mat4::RotationQuaternion(q)); }
inline Quat slerp(const Quat& q0, const Quat& q1, double t) { return Math::Slerp(q0, q1, float(t)); }
#ifndef QP_NO_EULER
inline Quat from_euler(double x, double y, double z) { return Quat::RotationEuler(make_vec3(x, y, z)); }
#endif
}  // namespace qp_adapter
// ============================ end of the adapter ============================
"#;

const GLM_ADAPTER: &str = r#"// ============================ ADAPTER: edit this section ============================
// The tests reach GLM (or your wrapper around it) only through the functions below. Change the
// bodies if you wrap GLM in your own types; leave the names and the signatures alone.
//   make_quat(w, x, y, z)      glm::quat's constructor takes w first (it stores x, y, z, w)
//   qw, qx, qy, qz             the four components
//   make_vec3, vx, vy, vz      the same for glm::vec3
//   entry(m, row, col)         GLM is column-major: the entry in row `row`, column `col` is
//                              m[col][row]
//   product(p, q)              the Hamilton product pq: p * q
//   conjugate, inverse, norm   glm::conjugate, glm::inverse (q* / |q|^2), glm::length
//   rotation_axis(axis, rad)   glm::angleAxis(angle, axis): radians, angle first
//   rotation_quaternion(q)     glm::mat4_cast(q): R_q for column vectors
//   rotate(q, v)               q * v
//   slerp(q0, q1, t)           glm::slerp (which takes the short way when dot < 0)
//   from_euler(x, y, z)        glm::quat(glm::vec3(x, y, z)): radians, x first, then y, then z
// Build: g++ -std=c++17 this_file.cpp && ./a.out   (GLM is header-only)
// The test main is in this file; define QP_NO_TEST_MAIN if your project already has one.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace qp_adapter {
using Quat = glm::quat;
using Vec3 = glm::vec3;
using Mat4 = glm::mat4;

inline Quat make_quat(double w, double x, double y, double z) { return Quat(float(w), float(x), float(y), float(z)); }
inline double qw(const Quat& q) { return q.w; }
inline double qx(const Quat& q) { return q.x; }
inline double qy(const Quat& q) { return q.y; }
inline double qz(const Quat& q) { return q.z; }
inline Vec3 make_vec3(double x, double y, double z) { return Vec3(float(x), float(y), float(z)); }
inline double vx(const Vec3& v) { return v.x; }
inline double vy(const Vec3& v) { return v.y; }
inline double vz(const Vec3& v) { return v.z; }
inline double entry(const Mat4& m, int row, int col) { return m[col][row]; }
inline Quat product(const Quat& p, const Quat& q) { return p * q; }
inline Quat conjugate(const Quat& q) { return glm::conjugate(q); }
inline Quat inverse(const Quat& q) { return glm::inverse(q); }
inline double norm(const Quat& q) { return glm::length(q); }
inline Quat rotation_axis(const Vec3& axis, double angle) { return glm::angleAxis(float(angle), axis); }
inline Mat4 rotation_quaternion(const Quat& q) { return glm::mat4_cast(q); }
inline Vec3 rotate(const Quat& q, const Vec3& v) { return q * v; }
inline Quat slerp(const Quat& q0, const Quat& q1, double t) { return glm::slerp(q0, q1, float(t)); }
#ifndef QP_NO_EULER
inline Quat from_euler(double x, double y, double z) { return Quat(make_vec3(x, y, z)); }
#endif
}  // namespace qp_adapter
// ============================ end of the adapter ============================
"#;

/// The comparisons, the same for every framework: each returns whether the values agree and a
/// message naming the case, the lecture's formula, both values and the largest difference.
const CHECKS: &str = r#"
// ---- The comparisons (no need to edit below this line) ----
#include <cmath>
#include <cstdio>
#include <string>

namespace qp {
struct Result {
    bool ok;
    std::string message;
};

inline std::string list(const double* v, int n) {
    std::string s = "(";
    char buf[32];
    for (int i = 0; i < n; ++i) {
        std::snprintf(buf, sizeof buf, "%.9g", v[i]);
        s += (i ? ", " : "") + std::string(buf);
    }
    return s + ")";
}

inline double worst(const double* got, const double* want, int n, double sign, int* at) {
    double d = 0.0;
    for (int i = 0; i < n; ++i) {
        const double e = std::fabs(got[i] - sign * want[i]);
        if (!(e <= d)) { d = std::isnan(e) ? INFINITY : e; *at = i; }
    }
    return d;
}

inline Result compare(const char* id, const char* formula, const double* got, const double* want,
                      int n, double tolerance, bool either_sign) {
    int at = 0, at_neg = 0;
    double d = worst(got, want, n, 1.0, &at);
    if (either_sign) {
        const double d_neg = worst(got, want, n, -1.0, &at_neg);
        if (d_neg < d) { d = d_neg; at = at_neg; }
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "largest difference %.3g at component %d, tolerance %.3g%s", d, at,
                  tolerance, either_sign ? " (q or -q: the same rotation)" : "");
    return {d <= tolerance, std::string("case ") + id + " checks " + formula + "\n  expected " +
                                list(want, n) + "\n  got      " + list(got, n) + "\n  " + buf};
}

inline Result quat(const char* id, const char* formula, const qp_adapter::Quat& q, double w, double x,
                   double y, double z, double tolerance, bool either_sign) {
    const double got[4] = {qp_adapter::qw(q), qp_adapter::qx(q), qp_adapter::qy(q), qp_adapter::qz(q)};
    const double want[4] = {w, x, y, z};
    return compare(id, formula, got, want, 4, tolerance, either_sign);
}

inline Result vec3(const char* id, const char* formula, const qp_adapter::Vec3& v, double x, double y,
                   double z, double tolerance) {
    const double got[3] = {qp_adapter::vx(v), qp_adapter::vy(v), qp_adapter::vz(v)};
    const double want[3] = {x, y, z};
    return compare(id, formula, got, want, 3, tolerance, false);
}

inline Result scalar(const char* id, const char* formula, double got, double want, double tolerance) {
    return compare(id, formula, &got, &want, 1, tolerance, false);
}

// want: the 16 entries row by row, entry (row, col) as the library holds it.
inline Result mat4(const char* id, const char* formula, const qp_adapter::Mat4& m, const double* want,
                   double tolerance) {
    double got[16];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) got[4 * r + c] = qp_adapter::entry(m, r, c);
    return compare(id, formula, got, want, 16, tolerance, false);
}
}  // namespace qp
"#;

fn framework_prelude(framework: &str) -> &'static str {
    match framework {
        "catch2" => {
            r#"
// ---- Catch2 (v3, or v2's single header) ----
#if defined(__has_include)
#if __has_include(<catch2/catch_test_macros.hpp>)
#define QP_CATCH2_V3
#endif
#endif
#ifdef QP_CATCH2_V3
#include <catch2/catch_test_macros.hpp>
#ifndef QP_NO_TEST_MAIN
// v3: link with Catch2::Catch2WithMain, or define QP_NO_TEST_MAIN and supply your own main.
#endif
#else
#ifndef QP_NO_TEST_MAIN
#define CATCH_CONFIG_MAIN
#endif
#include <catch2/catch.hpp>
#endif
#define QP_CHECK(result) do { const qp::Result qp_r = (result); INFO(qp_r.message); CHECK(qp_r.ok); } while (0)
"#
        }
        "gtest" => {
            r#"
// ---- GoogleTest: link with -lgtest -pthread (and -lgtest_main if you define QP_NO_TEST_MAIN) ----
#include <gtest/gtest.h>
#define QP_CHECK(result) do { const qp::Result qp_r = (result); EXPECT_TRUE(qp_r.ok) << qp_r.message; } while (0)
"#
        }
        _ => {
            r#"
// ---- doctest ----
#ifndef QP_NO_TEST_MAIN
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#endif
#include <doctest/doctest.h>
#define QP_CHECK(result) do { const qp::Result qp_r = (result); CHECK_MESSAGE(qp_r.ok, qp_r.message); } while (0)
"#
        }
    }
}

fn framework_epilogue(framework: &str) -> &'static str {
    if framework == "gtest" {
        "\n#ifndef QP_NO_TEST_MAIN\nint main(int argc, char** argv) {\n    ::testing::InitGoogleTest(&argc, argv);\n    return RUN_ALL_TESTS();\n}\n#endif\n"
    } else {
        ""
    }
}

/// A C++ string literal.
fn string(text: &str) -> String {
    let mut s = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => s.push_str("\\\""),
            '\\' => s.push_str("\\\\"),
            _ => s.push(c),
        }
    }
    s.push('"');
    s
}

fn quat_args(q: &[f64; 4]) -> String {
    format!(
        "make_quat({}, {}, {}, {})",
        literal(q[0]),
        literal(q[1]),
        literal(q[2]),
        literal(q[3])
    )
}

fn vec_args(v: &[f64; 3]) -> String {
    format!(
        "make_vec3({}, {}, {})",
        literal(v[0]),
        literal(v[1]),
        literal(v[2])
    )
}

fn call(operation: &Operation) -> String {
    match operation {
        Operation::Product { p, q } => format!("product({}, {})", quat_args(p), quat_args(q)),
        Operation::Conjugate { q } => format!("conjugate({})", quat_args(q)),
        Operation::Inverse { q } => format!("inverse({})", quat_args(q)),
        Operation::Norm { q } => format!("norm({})", quat_args(q)),
        Operation::RotationAxis { axis, angle } => {
            format!("rotation_axis({}, {})", vec_args(axis), literal(*angle))
        }
        Operation::RotationQuaternion { q } => format!("rotation_quaternion({})", quat_args(q)),
        Operation::Rotate { q, v } => format!("rotate({}, {})", quat_args(q), vec_args(v)),
        Operation::Slerp { q0, q1, t } => format!(
            "slerp({}, {}, {})",
            quat_args(q0),
            quat_args(q1),
            literal(*t)
        ),
        Operation::FromEuler { args } => format!(
            "from_euler({}, {}, {})",
            literal(args[0]),
            literal(args[1]),
            literal(args[2])
        ),
    }
}

fn check(case: &Case) -> String {
    let id = string(&case.id);
    let formula = string(case.formula);
    let tol = literal(case.tolerance);
    let got = call(&case.operation);
    match &case.expected {
        Expected::Quaternion { value, either_sign } => format!(
            "    QP_CHECK(qp::quat({id}, {formula}, {got},\n                      {}, {}, {}, {}, {tol}, {either_sign}));\n",
            literal(value[0]),
            literal(value[1]),
            literal(value[2]),
            literal(value[3])
        ),
        Expected::Vector(v) => format!(
            "    QP_CHECK(qp::vec3({id}, {formula}, {got},\n                      {}, {}, {}, {tol}));\n",
            literal(v[0]),
            literal(v[1]),
            literal(v[2])
        ),
        Expected::Scalar(s) => format!(
            "    QP_CHECK(qp::scalar({id}, {formula}, {got}, {}, {tol}));\n",
            literal(*s)
        ),
        Expected::Matrix(rows) => {
            let entries: Vec<String> = rows
                .iter()
                .map(|r| r.iter().map(|v| literal(*v)).collect::<Vec<_>>().join(", "))
                .collect();
            format!(
                "    const double want[16] = {{\n        {}}};\n    QP_CHECK(qp::mat4({id}, {formula}, {got}, want, {tol}));\n",
                entries.join(",\n        ")
            )
        }
    }
}

fn test_open(framework: &str, number: usize, case: &Case) -> String {
    let name = format!("{number:02} {}: {}", case.id, case.title);
    match framework {
        "gtest" => format!("// {name}\nTEST(Quaternion, {}) {{\n", case.id),
        "catch2" => format!("TEST_CASE({}, \"[quaternion]\") {{\n", string(&name)),
        _ => format!("TEST_CASE({}) {{\n", string(&name)),
    }
}

/// The whole C++ file.
pub(crate) fn write(header: &Header, cases: &[Case]) -> String {
    let mut out = String::new();
    for line in header.provenance(cases.len()) {
        out.push_str(&format!("// {line}\n"));
    }
    out.push_str("// Each case prints, when it fails, the lecture's formula it checks, both values and the\n// largest difference. Cases run in file order; the first failure is the one to read first.\n\n");
    out.push_str(adapter(header.convention.id));
    out.push_str(CHECKS);
    out.push_str(framework_prelude(header.framework));
    out.push('\n');
    for (n, case) in cases.iter().enumerate() {
        let euler = matches!(case.operation, Operation::FromEuler { .. });
        if euler {
            out.push_str("#ifndef QP_NO_EULER\n");
        }
        out.push_str(&test_open(header.framework, n + 1, case));
        out.push_str("    using namespace qp_adapter;\n");
        out.push_str(&check(case));
        out.push_str("}\n");
        if euler {
            out.push_str("#endif\n");
        }
        out.push('\n');
    }
    out.push_str(framework_epilogue(header.framework));
    out
}
