// One job computed (compute.hpp).
#include "compute.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <string>

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "sensitivities.hpp"

namespace tailsweep::jobs::internal {
namespace {

/// A column of `error` points, for a job that threw.
std::vector<engine::TrimPoint> failed_column(std::size_t n) {
  engine::TrimPoint p;
  p.status = engine::TrimStatus::kError;
  p.alpha_out = p.alpha_in = p.elevon = p.thrust = p.flight_path = p.residual =
      std::numeric_limits<double>::quiet_NaN();
  return std::vector<engine::TrimPoint>(n, p);
}

}  // namespace

outputs::TransitionCase compute_case(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                                     std::size_t c) {
  const CaseRow row = jobs.cases()[c];
  const TransitionCaseSpec& cs = spec.transitions[row.transition];
  outputs::TransitionCase out{row.design, cs.options.objective, cs.options.actuator, cs.options.initial,
                              cs.target_value, {}, {}};
  try {
    out.result = engine::solve_transition(vehicles[row.design], cs.options);
  } catch (const std::exception& e) {
    out.result.status = engine::TransitionStatus::kError;
    out.result.message = e.what();
  }
  if (!spec.sensitivity_parameters.empty())
    out.sensitivity = case_sensitivity(spec, vehicles[row.design], row.transition, out.result);
  return out;
}

JournalColumn compute_column(const Spec& spec, const JobList& jobs, const std::vector<model::Vehicle>& vehicles,
                             std::size_t k) {
  const ColumnRow row = jobs.columns()[k];
  const std::size_t n_pitch = spec.pitch_rad.size();
  JournalColumn out;
  const std::string where = "design " + std::to_string(row.design) + ", airspeed " +
                            std::to_string(spec.airspeed_mps[row.airspeed]) + " m/s: ";
  try {
    out.points = engine::trim_airspeed_column(vehicles[row.design], spec.airspeed_mps[row.airspeed], spec.pitch_rad,
                                              spec.trim, static_cast<std::uint64_t>(k) * n_pitch);
    const auto count = [&](engine::TrimStatus s) {
      return std::count_if(out.points.begin(), out.points.end(), [s](const engine::TrimPoint& p) { return p.status == s; });
    };
    if (const auto errors = count(engine::TrimStatus::kError); errors > 0)
      out.message = where + std::to_string(errors) + " point(s) with a non-finite residual";
    else if (const auto late = count(engine::TrimStatus::kTimeLimit); late > 0)
      out.message = where + "trim.time_limit (" + std::to_string(spec.trim.time_limit_s) + " s) reached, " +
                    std::to_string(late) + " pitch(es) not decided (status time_limit); no envelope for the design";
  } catch (const std::exception& e) {
    out.points = failed_column(n_pitch);
    out.message = where + e.what();
  }
  return out;
}

}  // namespace tailsweep::jobs::internal
