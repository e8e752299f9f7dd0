// The tally of a run (tally.hpp).
#include "tally.hpp"

namespace tailsweep::jobs::internal {

Tally::Tally(const Spec& spec, const JobList& jobs)
    : jobs_(jobs),
      n_pitch_(spec.pitch_rad.size()),
      n_airspeed_(spec.airspeed_mps.size()),
      spec_(spec),
      trimmed_(spec.design_count(), std::vector<std::uint8_t>(n_pitch_ * n_airspeed_, 0)),
      roots_(spec.design_count(), std::vector<engine::TrimVariables>(n_pitch_ * n_airspeed_)),
      column_counts_(jobs.columns().size()),
      column_messages_(jobs.columns().size()),
      case_status_(jobs.cases().size(), engine::TransitionStatus::kNotRun),
      paths_(spec.has_static() ? jobs.cases().size() : 0) {
  for (std::size_t d = 0; d < spec.design_count(); ++d) vehicles_.push_back(spec.design_vehicle(d));
}

void Tally::record_case(std::size_t c, const outputs::TransitionCase& out) {
  case_status_[c] = out.result.status;
  if (!paths_.empty()) {
    paths_[c].airspeed = out.result.trajectory.airspeed;
    for (const auto& s : out.result.trajectory.state) paths_[c].pitch.push_back(s[model::kTheta]);
  }
  ++cases_done_;
}

std::int64_t Tally::record_column(std::size_t k, const std::vector<engine::TrimPoint>& column, std::string message) {
  const ColumnRow& row = jobs_.columns()[k];
  auto& counts = column_counts_[k];
  for (std::size_t p = 0; p < n_pitch_; ++p) {
    const std::size_t i = p * n_airspeed_ + row.airspeed;
    trimmed_[row.design][i] = column[p].status == engine::TrimStatus::kTrimmed;
    if (trimmed_[row.design][i])
      roots_[row.design][i] = engine::trim_variables(vehicles_[row.design], spec_.airspeed_mps[row.airspeed], column[p]);
    ++counts[static_cast<std::size_t>(column[p].status)];
  }
  column_messages_[k] = std::move(message);
  ++columns_done_;
  return counts[static_cast<std::size_t>(engine::TrimStatus::kError)];
}

bool Tally::cut_short(std::size_t design) const {
  for (std::size_t a = 0; a < n_airspeed_; ++a)
    if (column_counts_[jobs_.column_of(design, a)][static_cast<std::size_t>(engine::TrimStatus::kTimeLimit)] > 0)
      return true;
  return false;
}

std::map<std::string, std::int64_t> Tally::point_counts() const {
  std::map<std::string, std::int64_t> out;
  if (column_counts_.empty()) return out;
  std::array<std::int64_t, enum_count<engine::TrimStatus>> total{};
  for (const auto& c : column_counts_)
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += c[i];
  for (std::size_t i = 0; i < total.size(); ++i)
    if (static_cast<engine::TrimStatus>(i) != engine::TrimStatus::kNotRun)
      out[std::string(to_string(static_cast<engine::TrimStatus>(i)))] = total[i];
  return out;
}

std::map<std::string, std::int64_t> Tally::case_counts() const {
  std::map<std::string, std::int64_t> out;
  for (engine::TransitionStatus s : case_status_) ++out[std::string(to_string(s))];
  return out;
}

std::vector<std::string> Tally::failures() const {
  std::vector<std::string> out;
  for (const std::string& m : column_messages_)
    if (!m.empty()) out.push_back(m);
  return out;
}

}  // namespace tailsweep::jobs::internal
