// 3-vectors and 3x3 matrices for the forward tool's inner loops. Simbody's
// Vec3 and Rotation would do, but Debian builds Simbody without NDEBUG:
// their constructors fill with NaN, and several operators are not inlined,
// which made them most of the cost of a derivative evaluation. These are
// plain inline structs; conversions to and from Simbody's types are at the
// edges only.
#pragma once

#include <cmath>

#include <SimTKcommon.h>

namespace kinesim::fd {

struct V3 {
  double x = 0, y = 0, z = 0;
  V3() = default;
  constexpr V3(double a, double b, double c) : x(a), y(b), z(c) {}
  explicit V3(const SimTK::Vec3& v) : x(v[0]), y(v[1]), z(v[2]) {}
  SimTK::Vec3 toVec3() const { return SimTK::Vec3(x, y, z); }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  V3& operator+=(const V3& o) {
    x += o.x, y += o.y, z += o.z;
    return *this;
  }
  V3& operator-=(const V3& o) {
    x -= o.x, y -= o.y, z -= o.z;
    return *this;
  }
  double norm() const { return std::sqrt(x * x + y * y + z * z); }
};

inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 operator*(const V3& a, double s) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Row-major 3x3.
struct M33 {
  double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  static M33 fromMat33(const SimTK::Mat33& a) {
    M33 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[3 * i + j] = a(i, j);
    return r;
  }
  static M33 fromRotation(const SimTK::Rotation& a) { return fromMat33(a.asMat33()); }
  // The rotation by `angle` about the unit vector u (Rodrigues).
  static M33 fromAngleAxis(double angle, const V3& u) {
    M33 r;
    if (angle == 0) return r;
    const double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
    r.m[0] = c + k * u.x * u.x;
    r.m[1] = k * u.x * u.y - s * u.z;
    r.m[2] = k * u.x * u.z + s * u.y;
    r.m[3] = k * u.y * u.x + s * u.z;
    r.m[4] = c + k * u.y * u.y;
    r.m[5] = k * u.y * u.z - s * u.x;
    r.m[6] = k * u.z * u.x - s * u.y;
    r.m[7] = k * u.z * u.y + s * u.x;
    r.m[8] = c + k * u.z * u.z;
    return r;
  }
  M33 transpose() const {
    M33 r;
    r.m[0] = m[0], r.m[1] = m[3], r.m[2] = m[6];
    r.m[3] = m[1], r.m[4] = m[4], r.m[5] = m[7];
    r.m[6] = m[2], r.m[7] = m[5], r.m[8] = m[8];
    return r;
  }
};

inline V3 operator*(const M33& a, const V3& v) {
  return {a.m[0] * v.x + a.m[1] * v.y + a.m[2] * v.z, a.m[3] * v.x + a.m[4] * v.y + a.m[5] * v.z,
          a.m[6] * v.x + a.m[7] * v.y + a.m[8] * v.z};
}

// Written out: GCC -O2 does not unroll the loops, and this product is the
// most frequent operation of the kinematics.
inline M33 operator*(const M33& A, const M33& B) {
  const double* a = A.m;
  const double* b = B.m;
  M33 r;
  r.m[0] = a[0] * b[0] + a[1] * b[3] + a[2] * b[6];
  r.m[1] = a[0] * b[1] + a[1] * b[4] + a[2] * b[7];
  r.m[2] = a[0] * b[2] + a[1] * b[5] + a[2] * b[8];
  r.m[3] = a[3] * b[0] + a[4] * b[3] + a[5] * b[6];
  r.m[4] = a[3] * b[1] + a[4] * b[4] + a[5] * b[7];
  r.m[5] = a[3] * b[2] + a[4] * b[5] + a[5] * b[8];
  r.m[6] = a[6] * b[0] + a[7] * b[3] + a[8] * b[6];
  r.m[7] = a[6] * b[1] + a[7] * b[4] + a[8] * b[7];
  r.m[8] = a[6] * b[2] + a[7] * b[5] + a[8] * b[8];
  return r;
}

// Aᵀ v without forming the transpose.
inline V3 transposeTimes(const M33& a, const V3& v) {
  return {a.m[0] * v.x + a.m[3] * v.y + a.m[6] * v.z, a.m[1] * v.x + a.m[4] * v.y + a.m[7] * v.z,
          a.m[2] * v.x + a.m[5] * v.y + a.m[8] * v.z};
}

inline bool isIdentity(const M33& a) {
  return a.m[0] == 1 && a.m[1] == 0 && a.m[2] == 0 && a.m[3] == 0 && a.m[4] == 1 && a.m[5] == 0 &&
         a.m[6] == 0 && a.m[7] == 0 && a.m[8] == 1;
}

// A rigid transform: x_G = R x + p.
struct Frame {
  M33 R;
  V3 p;
  static Frame fromTransform(const SimTK::Transform& X) {
    return {M33::fromRotation(X.R()), V3(X.p())};
  }
  V3 operator*(const V3& x) const { return R * x + p; }
};

}  // namespace kinesim::fd
