#pragma once

// Templated rotation helpers shared by the residuals (usable with ceres::Jet). Matrices are
// row-major T[9]. Include only from .cc files: it pulls in Ceres.

#include <ceres/rotation.h>

namespace rivage::slam::cost {

// R = Rz(yaw) Ry(pitch) Rx(roll) from rpy = (roll, pitch, yaw): the boat's world_from_boat.
template <typename T>
void EulerToRotation(const T* rpy, T* r) {
  using std::cos;
  using std::sin;
  const T cr = cos(rpy[0]), sr = sin(rpy[0]);
  const T cp = cos(rpy[1]), sp = sin(rpy[1]);
  const T cy = cos(rpy[2]), sy = sin(rpy[2]);
  r[0] = cy * cp;
  r[1] = cy * sp * sr - sy * cr;
  r[2] = cy * sp * cr + sy * sr;
  r[3] = sy * cp;
  r[4] = sy * sp * sr + cy * cr;
  r[5] = sy * sp * cr - cy * sr;
  r[6] = -sp;
  r[7] = cp * sr;
  r[8] = cp * cr;
}

template <typename T>
void MatMul(const T* a, const T* b, T* c) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}

// c = a^T b
template <typename T>
void MatTransposeMul(const T* a, const T* b, T* c) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[3 * i + j] = a[i] * b[j] + a[3 + i] * b[3 + j] + a[6 + i] * b[6 + j];
}

template <typename T>
void MatVec(const T* a, const T* v, T* out) {
  for (int i = 0; i < 3; ++i) out[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
}

template <typename T>
void MatTransposeVec(const T* a, const T* v, T* out) {
  for (int i = 0; i < 3; ++i) out[i] = a[i] * v[0] + a[3 + i] * v[1] + a[6 + i] * v[2];
}

// The rotation exp([w]x) of an angle-axis vector, and its inverse log (angle < pi).
template <typename T>
void ExpRotation(const T* w, T* r) {
  ceres::AngleAxisToRotationMatrix(w, ceres::RowMajorAdapter3x3(r));
}

template <typename T>
void LogRotation(const T* r, T* w) {
  ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(r), w);
}

// An angle difference wrapped to (-pi, pi], smooth away from +-pi.
template <typename T>
T WrappedDifference(const T& a, double b) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const T d = a - T(b);
  return atan2(sin(d), cos(d));
}

}  // namespace rivage::slam::cost
