// Static trim (docs/model.md section 5): for airspeed V and pitch theta, find
// (alpha_out, de, T) in the box alpha_out in [-90, 90] deg, |de| <= 25 deg,
// 0 <= T <= T_max(V cos alpha_out) with zero force and moment residuals.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tailsweep/model/enum_names.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::engine {

/// Outcome of one trim point. Values are those of the HDF5 `status` flags.
enum class TrimStatus : std::int8_t {
  kNotRun = 0,
  kTrimmed = 1,    ///< a root with J < trim.polish_tolerance was found
  kNoTrim = 2,     ///< fast: the feasible trim curve does not reach the pitch;
                   ///< paper: the best residual found exceeds no_trim_threshold
  kUndecided = 3,  ///< paper only: every retry ended between the two thresholds
  kError = 4,      ///< numerical failure (NaN) or exception
  kTimeLimit = 5,  ///< not decided: the static job reached trim.time_limit before this
                   ///< point (the points decided before it are the full run's answers)
};

/// Global search used by a trim.
enum class TrimMethod : std::uint8_t {
  kFast = 0,   ///< per-airspeed adaptive trace of the trim curve + damped Newton (default);
               ///< decides every point exactly
  kPaper = 1,  ///< evolutionary global search (NLopt) + damped Newton, as the paper
};

}  // namespace tailsweep::engine

template <>
struct tailsweep::EnumNames<tailsweep::engine::TrimStatus> {
  static constexpr std::array<std::string_view, 6> names{"not_run", "trimmed", "no_trim", "undecided", "error",
                                                        "time_limit"};
};
template <>
struct tailsweep::EnumNames<tailsweep::engine::TrimMethod> {
  static constexpr std::array<std::string_view, 2> names{"fast", "paper"};
};

namespace tailsweep::engine {

/// Options of the trim engine. Angles in rad, residuals in N^2 (J).
struct TrimOptions {
  TrimMethod method = TrimMethod::kFast;
  double trim_threshold = 1e-6;      ///< J below: the search found a trim basin (paper)
  double no_trim_threshold = 0.1;    ///< J above: no trim (paper)
  double polish_tolerance = 1e-12;   ///< J a returned trim is polished to
  int max_tries = 15;                ///< searches while J stays between thresholds
  int no_trim_tries = 3;             ///< searches that must all end above no_trim_threshold
                                     ///< before a point is declared no trim (<= max_tries)
  int newton_max_iterations = 60;    ///< damped-Newton iterations per start
  double elevon_limit_rad = 0.4363323129985824;  ///< |de| bound, 25 deg
  double alpha_limit_rad = 1.5707963267948966;   ///< |alpha_out| bound, 90 deg
  // fast method
  int curve_alpha_samples = 41;      ///< initial alpha_out samples of the trim curve, [8, 100000]
  int curve_thrust_samples = 9;      ///< throttle samples bracketing its roots, [3, 129]
  double curve_tolerance = 1e-2;     ///< alpha cells are halved until pitch (rad), elevon (rad)
                                     ///< and throttle are linear within this, (0, 0.1]
  double curve_min_cell = 1e-6;      ///< rad: folds and bound exits are located to this, (0, 0.01]
  /// fast: minimise J at every no-trim point for its `residual`; false (a
  /// boundary-only run, which stores no grid): only at pitches within
  /// 0.05 rad of the pitches the feasible curve reaches (where a trim the
  /// trace missed may hide); elsewhere the point is no_trim, residual NaN.
  bool no_trim_residual = true;
  // paper method
  int paper_max_evaluations = 4000;  ///< residual evaluations per global search
  int paper_population = 200;        ///< evolution-strategy population, 0: NLopt's default
  std::uint64_t seed = 1;            ///< spec seed; per-point seeds derive from it
  /// Wall time of one trim_airspeed_column call (a static job), s, in
  /// (0, 1e6]: checked before each pitch; the pitches not started by then
  /// get status time_limit (a point in progress finishes).
  double time_limit_s = 600;

  /// Empty if valid, else a message naming the first violated constraint.
  std::string validate() const;
};

/// One trim point. Angles in rad, thrust in N (total of both propellers).
struct TrimPoint {
  double alpha_out = 0;    ///< free-stream angle of attack, rad
  double alpha_in = 0;     ///< angle of attack in the slipstream, rad
  double elevon = 0;       ///< elevon deflection, rad
  double thrust = 0;       ///< total thrust, N
  double flight_path = 0;  ///< gamma = theta + pi/2 - alpha_out, rad
  double residual = 0;     ///< J = |R|^2 at the stored values, N^2; for a point that does
                           ///< not trim, the smallest J found (how far it is from trimming)
  std::int32_t roots = 0;  ///< distinct trims found (fast: every root on the curve;
                           ///< paper: 1 where it trims)
  std::int32_t iterations = 0;  ///< damped-Newton iterations, summed over all starts
  TrimStatus status = TrimStatus::kNotRun;
};

/// Decision variables of the trim: alpha_out (rad), elevon (rad), throttle
/// s in [0, 1] with T = s T_max(V cos alpha_out).
struct TrimVariables {
  double alpha_out = 0;
  double elevon = 0;
  double throttle = 0;
};

/// The decision variables of a trimmed point at airspeed V (m/s): its
/// alpha_out, elevon and the throttle of its thrust.
TrimVariables trim_variables(const model::Vehicle& v, double airspeed_mps, const TrimPoint& p);

/// Residual R = [m u_dot, m w_dot, Iyy q_dot] (N, N, N m) at q = 0.
std::array<double, 3> trim_residual(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                                    const TrimVariables& x);

/// Residual and its exact Jacobian d R / d (alpha_out, elevon, throttle).
void trim_residual_jacobian(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                            const TrimVariables& x, std::array<double, 3>& r,
                            std::array<std::array<double, 3>, 3>& jac);

/// Trims every pitch of `pitch_rad` at one airspeed (m/s); returns one point
/// per pitch, in order. `point_index0` is the global index of the first
/// point, used only to derive per-point random seeds. Never throws for an
/// expected outcome; each point carries its status. The stored root is the
/// one with the smallest |alpha_out| that the method finds (attached flow);
/// `fast` finds every root. Once `options.time_limit_s` has passed, the
/// remaining pitches get status kTimeLimit (NaN values, 0 roots).
std::vector<TrimPoint> trim_airspeed_column(const model::Vehicle& v, double airspeed_mps,
                                            std::span<const double> pitch_rad,
                                            const TrimOptions& options,
                                            std::uint64_t point_index0 = 0);

/// Trims one (V, theta) point (see trim_airspeed_column).
TrimPoint trim_point(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                     const TrimOptions& options, std::uint64_t point_index = 0);

}  // namespace tailsweep::engine
