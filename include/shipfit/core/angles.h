// Angle helpers. SI (radians) inside shipfit; degrees only at I/O.
#ifndef SHIPFIT_CORE_ANGLES_H_
#define SHIPFIT_CORE_ANGLES_H_

#include <cmath>

namespace shipfit {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

inline double DegToRad(double deg) { return deg * kDegToRad; }
inline double RadToDeg(double rad) { return rad * kRadToDeg; }

// Wraps an angle to (-pi, pi] with a ceil, so it works for Jets (after Ceres' pose_graph_2d).
template <typename T>
inline T NormalizeAngle(const T& angle) {
  using std::ceil;
  const T two_pi(2.0 * kPi);
  return angle - two_pi * ceil((angle - T(kPi)) / two_pi);
}

}  // namespace shipfit

#endif  // SHIPFIT_CORE_ANGLES_H_
