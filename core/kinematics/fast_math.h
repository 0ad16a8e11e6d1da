// Plain 3-vectors, 3x3 matrices and rigid transforms for kinematic inner
// loops: IK's FastKinematics and the forward tool's tree dynamics and muscle
// paths. Debian's Simbody is built without NDEBUG, so its Vec3 fills every
// default-constructed value with NaN and Transform composition is an
// out-of-line call; these are trivially inlined instead (about 3x less work
// per pose in FastKinematics). Conversions to SimTK types are at the edges.
#pragma once

#include <cmath>

#include <SimTKcommon.h>

namespace kinesim::fast {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3() = default;
  constexpr Vec3(double a, double b, double c) : x(a), y(b), z(c) {}
  explicit Vec3(const SimTK::Vec3& v) : x(v[0]), y(v[1]), z(v[2]) {}
  SimTK::Vec3 toSimTK() const { return SimTK::Vec3(x, y, z); }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  double norm() const { return std::sqrt(x * x + y * y + z * z); }
  Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 operator*(const Vec3& a, double s) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline bool isZero(const Vec3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

// Row-major.
struct Mat33 {
  double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Mat33() = default;
  explicit Mat33(const SimTK::Mat33& a) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[3 * i + j] = a(i, j);
  }
  static Mat33 zero() {
    Mat33 r;
    for (double& v : r.m) v = 0;
    return r;
  }
  double operator()(int i, int j) const { return m[3 * i + j]; }
  double& operator()(int i, int j) { return m[3 * i + j]; }
  Mat33& operator+=(const Mat33& o) {
    for (int i = 0; i < 9; ++i) m[i] += o.m[i];
    return *this;
  }
};

inline Vec3 operator*(const Mat33& R, const Vec3& v) {
  const double* m = R.m;
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
          m[6] * v.x + m[7] * v.y + m[8] * v.z};
}
// Rᵀ v.
inline Vec3 multiplyTransposed(const Mat33& R, const Vec3& v) {
  const double* m = R.m;
  return {m[0] * v.x + m[3] * v.y + m[6] * v.z, m[1] * v.x + m[4] * v.y + m[7] * v.z,
          m[2] * v.x + m[5] * v.y + m[8] * v.z};
}
// Written out: GCC -O2 does not unroll the loops, and this product is the
// most frequent operation of the forward tool's kinematics.
inline Mat33 operator*(const Mat33& A, const Mat33& B) {
  const double* a = A.m;
  const double* b = B.m;
  Mat33 r;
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
inline Mat33 transpose(const Mat33& A) {
  Mat33 T;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T.m[3 * i + j] = A.m[3 * j + i];
  return T;
}
inline bool isIdentity(const Mat33& a) {
  return a.m[0] == 1 && a.m[1] == 0 && a.m[2] == 0 && a.m[3] == 0 && a.m[4] == 1 && a.m[5] == 0 &&
         a.m[6] == 0 && a.m[7] == 0 && a.m[8] == 1;
}
// Right-handed rotation by angle about the unit axis a (Rodrigues); the
// identity exactly, without sin and cos, at angle 0 (joint axes at rest).
inline Mat33 rotationAbout(const Vec3& a, double angle) {
  if (angle == 0) return Mat33();
  const double s = std::sin(angle), c = std::cos(angle), t = 1 - c;
  Mat33 R;
  R.m[0] = c + t * a.x * a.x;
  R.m[1] = t * a.x * a.y - s * a.z;
  R.m[2] = t * a.x * a.z + s * a.y;
  R.m[3] = t * a.x * a.y + s * a.z;
  R.m[4] = c + t * a.y * a.y;
  R.m[5] = t * a.y * a.z - s * a.x;
  R.m[6] = t * a.x * a.z - s * a.y;
  R.m[7] = t * a.y * a.z + s * a.x;
  R.m[8] = c + t * a.z * a.z;
  return R;
}

// x_G = R x_B + p.
struct Transform {
  Mat33 R;
  Vec3 p;
  Transform() = default;
  Transform(const Mat33& r, const Vec3& t) : R(r), p(t) {}
  explicit Transform(const SimTK::Transform& X) : p(X.p()) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R.m[3 * i + j] = X.R()[i][j];
  }
  SimTK::Transform toSimTK() const {
    SimTK::Mat33 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = R.m[3 * i + j];
    return SimTK::Transform(SimTK::Rotation(m, true), p.toSimTK());
  }
};

inline Transform operator*(const Transform& A, const Transform& B) {
  return Transform(A.R * B.R, A.R * B.p + A.p);
}
inline Vec3 operator*(const Transform& X, const Vec3& v) { return X.R * v + X.p; }
inline Transform inverse(const Transform& X) {
  const Mat33 Rt = transpose(X.R);
  return Transform(Rt, -(Rt * X.p));
}

}  // namespace kinesim::fast
