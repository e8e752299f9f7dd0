// Scalar helpers shared by double and forward-mode AD (Eigen::AutoDiffScalar)
// evaluations of the model. Not part of the public interface.
#pragma once

#include <cmath>
#include <type_traits>

namespace tailsweep::model::internal {

/// The plain value of a double or of an AD scalar.
template <class S>
inline double value(const S& x) {
  if constexpr (std::is_arithmetic_v<S>)
    return static_cast<double>(x);
  else
    return x.value();
}

/// sqrt(x) for x >= 0 whose derivative is taken as zero at x = 0 (the model
/// evaluates it at rest, where the true derivative is unbounded).
template <class S>
inline S safe_sqrt(const S& x) {
  using std::sqrt;
  if (value(x) <= 0.0) return S(0.0);
  return S(sqrt(x));
}

/// Angle of the planar vector (a, b) from the a axis, atan2(b, a); zero for a
/// zero vector (a region without flow carries no force). For AD scalars the
/// derivative is formed here: Eigen's own atan2 returns a dynamic-size
/// derivative and so allocates on every call.
template <class S>
inline S angle_of(const S& a, const S& b) {
  using std::atan2;
  if (value(a) == 0.0 && value(b) == 0.0) return S(0.0);
  if constexpr (std::is_arithmetic_v<S>) {
    return atan2(b, a);
  } else {
    const double av = a.value(), bv = b.value();
    S r(atan2(bv, av));
    r.derivatives() = (av * b.derivatives() - bv * a.derivatives()) / (av * av + bv * bv);
    return r;
  }
}

/// x^p for x > 0, the exponent a double (std::pow; for an AD x one pow, the
/// derivative p x^p / x) or the AD scalar S itself (exp(p log x):
/// derivatives in the exponent too).
template <class S, class P>
inline S power(const S& x, const P& p) {
  using std::exp;
  using std::log;
  using std::pow;
  if constexpr (std::is_arithmetic_v<S>) {
    return pow(x, p);
  } else if constexpr (std::is_arithmetic_v<P>) {
    const double xv = x.value(), r = pow(xv, p);
    S out(r);
    out.derivatives() = x.derivatives() * (p * r / xv);
    return out;
  } else {
    return S(exp(p * log(x)));
  }
}

/// Logistic-type factor e / (1 + e) with e = exp(x), exponent clipped so that
/// it cannot overflow; the clip is far outside where it changes a digit.
template <class S>
inline S exp_ratio(const S& x) {
  using std::exp;
  constexpr double kClip = 60.0;
  if (value(x) > kClip) return S(1.0) / (S(1.0) + S(exp(-x)));
  const S e = exp(x < S(-kClip) ? S(-kClip) : x);
  return e / (S(1.0) + e);
}

}  // namespace tailsweep::model::internal
