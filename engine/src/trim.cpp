// Trim entry points: option checks, names, and dispatch to the methods.
#include "tailsweep/engine/trim.hpp"

#include <sstream>

#include "trim_fast.hpp"
#include "trim_paper.hpp"

namespace tailsweep::engine {

std::string TrimOptions::validate() const {
  std::ostringstream e;
  if (!(trim_threshold > 0)) e << "trim.trim_threshold = " << trim_threshold << ": must be > 0";
  else if (!(no_trim_threshold >= trim_threshold))
    e << "trim.no_trim_threshold = " << no_trim_threshold << ": must be >= trim_threshold (" << trim_threshold << ")";
  else if (!(polish_tolerance > 0 && polish_tolerance <= trim_threshold))
    e << "trim.polish_tolerance = " << polish_tolerance << ": must be in (0, trim_threshold]";
  else if (max_tries < 1) e << "trim.max_tries = " << max_tries << ": must be >= 1";
  else if (no_trim_tries < 1 || no_trim_tries > max_tries)
    e << "trim.no_trim_tries = " << no_trim_tries << ": must be in [1, max_tries = " << max_tries << "]";
  else if (newton_max_iterations < 1) e << "trim.newton_max_iterations = " << newton_max_iterations << ": must be >= 1";
  else if (!(elevon_limit_rad > 0)) e << "trim.elevon_limit = " << elevon_limit_rad << ": must be > 0";
  else if (!(alpha_limit_rad > 0 && alpha_limit_rad <= 1.5707963267948966))
    e << "trim.alpha_limit = " << alpha_limit_rad << " rad: must be in (0, 90] deg";
  else if (curve_alpha_samples < 8) e << "trim.curve_alpha_samples = " << curve_alpha_samples << ": must be >= 8";
  else if (curve_thrust_samples < 3) e << "trim.curve_thrust_samples = " << curve_thrust_samples << ": must be >= 3";
  else if (paper_max_evaluations < 100) e << "trim.paper_max_evaluations = " << paper_max_evaluations << ": must be >= 100";
  else if (paper_population < 0) e << "trim.paper_population = " << paper_population << ": must be >= 0";
  return e.str();
}

std::vector<TrimPoint> trim_airspeed_column(const model::Vehicle& v, double airspeed_mps,
                                            std::span<const double> pitch_rad,
                                            const TrimOptions& options, std::uint64_t point_index0) {
  if (options.method == TrimMethod::kFast)
    return internal::trim_column_fast(v, airspeed_mps, pitch_rad, options, point_index0);
  std::vector<TrimPoint> out;
  out.reserve(pitch_rad.size());
  for (std::size_t j = 0; j < pitch_rad.size(); ++j)
    out.push_back(internal::trim_point_paper(v, airspeed_mps, pitch_rad[j], options, point_index0 + j));
  return out;
}

TrimPoint trim_point(const model::Vehicle& v, double airspeed_mps, double pitch_rad,
                     const TrimOptions& options, std::uint64_t point_index) {
  return trim_airspeed_column(v, airspeed_mps, std::span<const double>(&pitch_rad, 1), options,
                              point_index)
      .front();
}

}  // namespace tailsweep::engine
