// A correct implementation of the VGP334 course library's quaternion functions, written for the
// test suite from the lecture's formulas (quaternions-lecture.md), in the course library's
// style: float, Quaternion(w, x, y, z), Matrix4 with _11.._44 row by row, row vectors
// (v' = v M, so Matrix4::RotationQuaternion is R_q transposed).
//
// tests/cpp/run.sh compiles the exported doctest file against it, and against five broken
// versions, each made by defining one of these before including this header:
//   QP_BROKEN_QP               the product returns qp instead of pq
//   QP_BROKEN_FULL_ANGLE       RotationAxis uses theta where the lecture has theta/2
//   QP_BROKEN_UNTRANSPOSED     RotationQuaternion returns R_q itself, not its transpose
//   QP_BROKEN_CONJUGATE_INVERSE Inverse returns the conjugate, right only when |q| = 1
//   QP_BROKEN_SLERP_NO_DOT     Slerp without the dot-product (direction) check
#pragma once
#include <cmath>

namespace Math {

struct Vector3 {
    float x = 0.0f, y = 0.0f, z = 0.0f;
    Vector3() = default;
    Vector3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
};

struct Quaternion {
    float w = 1.0f, x = 0.0f, y = 0.0f, z = 0.0f;
    Quaternion() = default;
    Quaternion(float w_, float x_, float y_, float z_) : w(w_), x(x_), y(y_), z(z_) {}
    static Quaternion RotationAxis(const Vector3& axis, float rad);
    static Quaternion RotationEuler(const Vector3& euler);
};

struct Matrix4 {
    float _11 = 1, _12 = 0, _13 = 0, _14 = 0;
    float _21 = 0, _22 = 1, _23 = 0, _24 = 0;
    float _31 = 0, _32 = 0, _33 = 1, _34 = 0;
    float _41 = 0, _42 = 0, _43 = 0, _44 = 1;
    static Matrix4 RotationQuaternion(const Quaternion& q);
};

// The Hamilton product (5.10).
inline Quaternion Hamilton(const Quaternion& p, const Quaternion& q) {
    return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
            p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
            p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
            p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}

inline Quaternion operator*(const Quaternion& p, const Quaternion& q) {
#ifdef QP_BROKEN_QP
    return Hamilton(q, p);
#else
    return Hamilton(p, q);
#endif
}

inline float Dot(const Quaternion& p, const Quaternion& q) { return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z; }
inline float Magnitude(const Quaternion& q) { return std::sqrt(Dot(q, q)); }
inline Quaternion Conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Quaternion Scale(const Quaternion& q, float s) { return {q.w * s, q.x * s, q.y * s, q.z * s}; }
inline Quaternion Normalize(const Quaternion& q) { return Scale(q, 1.0f / Magnitude(q)); }

inline Quaternion Inverse(const Quaternion& q) {
#ifdef QP_BROKEN_CONJUGATE_INVERSE
    return Conjugate(q);
#else
    return Scale(Conjugate(q), 1.0f / Dot(q, q));
#endif
}

inline Quaternion Quaternion::RotationAxis(const Vector3& axis, float rad) {
#ifdef QP_BROKEN_FULL_ANGLE
    const float half = rad;
#else
    const float half = rad * 0.5f;
#endif
    const float s = std::sin(half);
    return {std::cos(half), axis.x * s, axis.y * s, axis.z * s};
}

// x first, then y, then z about the fixed axes: q = q_z(z) q_y(y) q_x(x).
inline Quaternion Quaternion::RotationEuler(const Vector3& e) {
    const Quaternion qx = RotationAxis({1, 0, 0}, e.x);
    const Quaternion qy = RotationAxis({0, 1, 0}, e.y);
    const Quaternion qz = RotationAxis({0, 0, 1}, e.z);
    return Hamilton(Hamilton(qz, qy), qx);
}

inline Matrix4 Matrix4::RotationQuaternion(const Quaternion& q) {
    const float w = q.w, x = q.x, y = q.y, z = q.z;
    // R_q as the lecture prints it, for column vectors.
    const float r[3][3] = {{1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y},
                           {2 * x * y + 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * w * x},
                           {2 * x * z - 2 * w * y, 2 * y * z + 2 * w * x, 1 - 2 * x * x - 2 * y * y}};
    Matrix4 m;
#ifdef QP_BROKEN_UNTRANSPOSED
#define QP_R(row, col) r[row][col]
#else
#define QP_R(row, col) r[col][row]
#endif
    m._11 = QP_R(0, 0); m._12 = QP_R(0, 1); m._13 = QP_R(0, 2);
    m._21 = QP_R(1, 0); m._22 = QP_R(1, 1); m._23 = QP_R(1, 2);
    m._31 = QP_R(2, 0); m._32 = QP_R(2, 1); m._33 = QP_R(2, 2);
#undef QP_R
    return m;
}

// A row vector times the upper 3x3 part: v' = v M.
inline Vector3 TransformNormal(const Vector3& v, const Matrix4& m) {
    return {v.x * m._11 + v.y * m._21 + v.z * m._31,
            v.x * m._12 + v.y * m._22 + v.z * m._32,
            v.x * m._13 + v.y * m._23 + v.z * m._33};
}

inline Quaternion Slerp(const Quaternion& q0, const Quaternion& q1, float t) {
    Quaternion end = q1;
    float d = Dot(q0, q1);
#ifndef QP_BROKEN_SLERP_NO_DOT
    if (d < 0.0f) {
        end = Scale(q1, -1.0f);
        d = -d;
    }
#endif
    if (d > 0.9995f) {  // nearly equal: nlerp, as sin(Omega) is close to 0
        const Quaternion l = {q0.w + t * (end.w - q0.w), q0.x + t * (end.x - q0.x),
                              q0.y + t * (end.y - q0.y), q0.z + t * (end.z - q0.z)};
        return Normalize(l);
    }
    const float omega = std::acos(d);
    const float s = std::sin(omega);
    const float a = std::sin((1.0f - t) * omega) / s;
    const float b = std::sin(t * omega) / s;
    return {a * q0.w + b * end.w, a * q0.x + b * end.x, a * q0.y + b * end.y, a * q0.z + b * end.z};
}

}  // namespace Math
