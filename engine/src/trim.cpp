// Trim entry points: option checks, names, and dispatch to the methods.
#include "tailsweep/engine/trim.hpp"

#include <cmath>
#include <sstream>

#include "tailsweep/model/propulsion.hpp"

#include "trim_deadline.hpp"
#include "trim_fast.hpp"
#include "trim_paper.hpp"

namespace tailsweep::engine {

TrimVariables trim_variables(const model::Vehicle& v, double airspeed_mps, const TrimPoint& p) {
  const double limit = model::thrust_limit(v, airspeed_mps * std::cos(p.alpha_out));
  return {p.alpha_out, p.elevon, limit > 0 ? p.thrust / limit : 0.0};
}

std::string TrimOptions::validate() const {
  std::ostringstream e;
  if (!(trim_threshold > 0)) e << "trim.trim_threshold = " << trim_threshold << ": must be > 0";
  else if (!(no_trim_threshold >= trim_threshold))
    e << "trim.no_trim_threshold = " << no_trim_threshold << ": must be >= trim_threshold (" << trim_threshold << ")";
  else if (!(polish_tolerance > 0 && polish_tolerance <= trim_threshold))
    e << "trim.polish_tolerance = " << polish_tolerance << ": must be in (0, trim_threshold]";
  else if (max_tries < 1 || max_tries > 1000) e << "trim.max_tries = " << max_tries << ": must be in [1, 1000]";
  else if (no_trim_tries < 1 || no_trim_tries > max_tries)
    e << "trim.no_trim_tries = " << no_trim_tries << ": must be in [1, max_tries = " << max_tries << "]";
  else if (newton_max_iterations < 1 || newton_max_iterations > 10000)
    e << "trim.newton_max_iterations = " << newton_max_iterations << ": must be in [1, 10000]";
  else if (!(elevon_limit_rad > 0)) e << "trim.elevon_limit = " << elevon_limit_rad << ": must be > 0";
  else if (!(alpha_limit_rad > 0 && alpha_limit_rad <= 1.5707963267948966))
    e << "trim.alpha_limit = " << alpha_limit_rad << " rad: must be in (0, 90] deg";
  else if (curve_alpha_samples < 8 || curve_alpha_samples > 100000)
    e << "trim.curve_alpha_samples = " << curve_alpha_samples << ": must be in [8, 100000]";
  else if (curve_thrust_samples < 3 || curve_thrust_samples > 129)
    e << "trim.curve_thrust_samples = " << curve_thrust_samples << ": must be in [3, 129]";
  else if (!(curve_tolerance > 0 && curve_tolerance <= 0.1))
    e << "trim.curve_tolerance = " << curve_tolerance << ": must be in (0, 0.1]";
  else if (!(curve_min_cell > 0 && curve_min_cell <= 0.01))
    e << "trim.curve_min_cell = " << curve_min_cell << " rad: must be in (0, 0.01]";
  else if (paper_max_evaluations < 100 || paper_max_evaluations > 10000000)
    e << "trim.paper_max_evaluations = " << paper_max_evaluations << ": must be in [100, 10000000]";
  else if (paper_population < 0 || paper_population > 100000)
    e << "trim.paper_population = " << paper_population << ": must be in [0, 100000]";
  else if (!(time_limit_s > 0 && time_limit_s <= 1e6))
    e << "trim.time_limit = " << time_limit_s << " s: must be in (0, 1e6]";
  return e.str();
}

std::vector<TrimPoint> trim_airspeed_column(const model::Vehicle& v, double airspeed_mps,
                                            std::span<const double> pitch_rad,
                                            const TrimOptions& options, std::uint64_t point_index0) {
  const internal::Deadline deadline = internal::deadline_after(options.time_limit_s);
  if (options.method == TrimMethod::kFast)
    return internal::trim_column_fast(v, airspeed_mps, pitch_rad, options, deadline);
  std::vector<TrimPoint> out;
  out.reserve(pitch_rad.size());
  for (std::size_t j = 0; j < pitch_rad.size(); ++j)
    out.push_back(internal::passed(deadline)
                      ? internal::time_limit_point()
                      : internal::trim_point_paper(v, airspeed_mps, pitch_rad[j], options, point_index0 + j));
  return out;
}

TrimPoint trim_point(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                     const TrimOptions& options, std::uint64_t point_index) {
  return trim_airspeed_column(v, airspeed_mps, std::span<const double>(&pitch_rad, 1), options,
                              point_index)
      .front();
}

}  // namespace tailsweep::engine
