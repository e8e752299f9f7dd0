// The trim curve of one airspeed (private to the engine). With q = 0 the
// loads are affine in the elevon, so for a given alpha_out and throttle s
// the moment balance fixes the elevon; the remaining aero + thrust force
// must then equal the weight in magnitude, and its direction *is* the
// pitch. The trims of every pitch at this airspeed therefore lie on one
// curve in the (alpha_out, s) plane, the zero set of
// E(alpha, s) = |F(alpha, s)| - m g, traced here adaptively.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "tailsweep/engine/trim.hpp"

namespace tailsweep::engine::internal {

/// A point of the trim curve. Angles in rad.
struct CurvePoint {
  double alpha;     ///< alpha_out, rad
  double throttle;  ///< s in [0, 1]
  double elevon;    ///< from the moment balance, rad (may lie beyond its bound)
  double pitch;     ///< direction of the aero + thrust force, rad
};

/// A straight piece of the curve between two resolved points.
struct CurveSegment {
  CurvePoint a, b;
};

/// The curve of one airspeed (m/s), as segments in increasing alpha_out.
/// At V = 0 alpha_out is undefined: each root in s is one degenerate
/// segment (a == b).
struct TrimCurve {
  double airspeed = 0;
  std::vector<CurveSegment> segments;
};

/// Traces the curve over alpha_out in [-alpha_limit, alpha_limit] and s in
/// [0, 1]: every root in s of E at an alpha (sign changes of
/// `curve_thrust_samples` samples and the extrema between them), alpha
/// cells halved until pitch, elevon and throttle are linear within
/// `curve_tolerance` and the number of roots and the sign of dpitch/dalpha
/// agree at both ends; folds, throttle-bound exits and pitch extrema are
/// so localised to `curve_min_cell`.
TrimCurve trace_trim_curve(const model::Vehicle& v, double airspeed, const TrimOptions& o);

/// Seeds (alpha_out, elevon, throttle) where the curve crosses `pitch`
/// (rad) with |elevon| within `elevon_limit` plus a margin, into `seeds`
/// (cleared first), in increasing alpha_out.
void curve_seeds(const TrimCurve& c, double pitch, double elevon_limit, std::vector<TrimVariables>& seeds);

/// The pitches (rad) the feasible part (|elevon| <= elevon_limit) of the
/// curve reaches, as sorted disjoint closed intervals.
std::vector<std::pair<double, double>> feasible_pitch(const TrimCurve& c, double elevon_limit);

/// The feasible curve point whose pitch is nearest `pitch`, and the curve
/// point (feasible or not) nearest it: starts of the infeasibility search.
std::array<TrimVariables, 2> nearest_on_curve(const TrimCurve& c, double pitch, double elevon_limit);

}  // namespace tailsweep::engine::internal
