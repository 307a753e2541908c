// Scalar utilities that work for double and for ceres::Jet alike.
//
// Since Ceres 2.1, isfinite() and comparisons on a Jet look only at the scalar part. AllFinite()
// checks the derivative lanes too, so divergence guards catch a NaN in a derivative
// (docs/identification.md §4).
#ifndef SHIPFIT_CORE_SCALAR_H_
#define SHIPFIT_CORE_SCALAR_H_

#include <cmath>

namespace shipfit {

// The scalar part. The template serves ceres::Jet (members a and v) without including Ceres here.
inline double Value(double x) { return x; }
template <typename J>
inline double Value(const J& x) { return x.a; }

inline bool AllFinite(double x) { return std::isfinite(x); }
template <typename J>
inline bool AllFinite(const J& x) { return std::isfinite(x.a) && x.v.allFinite(); }

}  // namespace shipfit

#endif  // SHIPFIT_CORE_SCALAR_H_
