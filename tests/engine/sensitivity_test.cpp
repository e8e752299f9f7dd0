// Corridor sensitivities against central differences of full re-solves:
// each interval end of the reference vehicle's -90, -45 and -30 degree
// rows and of the hover row (ends on each of the three bounds, and a fold
// of the trim curve at -30 degree) is re-located with one parameter moved by a relative
// 1e-3 either way (the trim at the same inside airspeed re-solved for the
// moved vehicle, then the end solved from it), and the difference quotient
// must match the implicit-function derivative to 1 %, up to what the end
// tolerance allows a difference quotient to resolve.
#include "tailsweep/engine/sensitivity.hpp"

#include <cmath>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "tailsweep/model/units.hpp"

namespace tailsweep::engine {
namespace {

using model::deg_to_rad;

constexpr double kStep = 1e-3;  // relative step of the re-solves

struct End {
  double pitch, inside, outside;
  EndPoint point;
};

/// The non-clipped ends of the row `pitch` over 0, 1, ..., 30 m/s.
std::vector<End> row_ends(double pitch) {
  const model::Vehicle v;
  const TrimOptions o;
  std::vector<double> airspeed;
  std::vector<std::uint8_t> trimmed;
  std::vector<TrimVariables> roots;
  for (int a = 0; a <= 30; ++a) {
    airspeed.push_back(a);
    const TrimPoint p = trim_point(v, a, pitch, o);
    trimmed.push_back(p.status == TrimStatus::kTrimmed);
    roots.push_back(p.status == TrimStatus::kTrimmed ? trim_variables(v, a, p) : TrimVariables{});
  }
  std::vector<IntervalEndPoints> ends;
  const auto intervals = row_intervals(v, o, pitch, airspeed, trimmed, roots, &ends);
  std::vector<End> out;
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    // The grid airspeeds next to each end: inside trims, outside does not.
    if (ends[i].lo) out.push_back({pitch, std::ceil(ends[i].lo->airspeed), std::floor(ends[i].lo->airspeed), *ends[i].lo});
    if (ends[i].hi) out.push_back({pitch, std::floor(ends[i].hi->airspeed), std::ceil(ends[i].hi->airspeed), *ends[i].hi});
  }
  return out;
}

/// The reference vehicle with parameter `key` (file units) moved by
/// -+kStep of its value: its index in the parameter table, the step h and
/// the vehicles at p + h and p - h.
struct Perturbed {
  std::size_t index;
  double h;
  model::Vehicle plus, minus;
};
Perturbed perturbed(std::string_view key) {
  const model::ParameterInfo& info = *model::find_parameter(key);
  const double p0 = model::get_file_value(model::Vehicle{}, info);
  Perturbed out{static_cast<std::size_t>(&info - model::parameter_table().data()), kStep * std::abs(p0), {}, {}};
  model::set_file_value(out.plus, info, p0 + out.h);
  model::set_file_value(out.minus, info, p0 - out.h);
  return out;
}

double resolved_end(const model::Vehicle& v, const End& e) {
  const TrimOptions o;
  const TrimPoint p = trim_point(v, e.inside, e.pitch, o);
  EXPECT_EQ(p.status, TrimStatus::kTrimmed);
  return interval_end(v, o, e.pitch, e.inside, trim_variables(v, e.inside, p), e.outside);
}

TEST(CorridorSensitivity, EndsMatchCentralDifferencesOfReSolves) {
  const std::vector<std::string_view> keys{"m", "S", "CLa", "alpha_0", "T_static", "CD0"};
  int checked = 0, folds = 0;
  for (const double pitch_deg : {-90.0, -45.0, -30.0, 0.0}) {
    for (const End& e : row_ends(deg_to_rad(pitch_deg))) {
      ASSERT_NE(e.point.kind, EndKind::kUnresolved);
      folds += e.point.kind == EndKind::kFold;
      const auto d = end_sensitivity(model::Vehicle{}, e.pitch, e.point);
      for (const std::string_view key : keys) {
        const auto [j, h, plus, minus] = perturbed(key);
        const double fd = (resolved_end(plus, e) - resolved_end(minus, e)) / (2 * h);
        // Each end is located to kCorridorTolerance: a difference quotient
        // resolves no finer than 2 kCorridorTolerance / (2 h).
        const double floor = kCorridorTolerance / h;
        EXPECT_NEAR(d[j], fd, 0.01 * std::abs(fd) + floor)
            << key << " at pitch " << pitch_deg << " deg, end " << e.point.airspeed << " m/s";
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 4 * 6);  // at least one end per row
  EXPECT_GE(folds, 1);
}

TEST(CorridorSensitivity, ParametersOutsideTheTrimEquationsDoNotMoveAnEnd) {
  for (const End& e : row_ends(deg_to_rad(-90.0))) {
    const auto d = end_sensitivity(model::Vehicle{}, e.pitch, e.point);
    for (const std::string_view key : {"Iyy", "Cmq", "w_T", "w_de", "tau"})
      EXPECT_EQ(d[model::find_parameter(key) - model::parameter_table().data()], 0.0) << key;
  }
}

// Grid points across the corridor (the file's d_alpha_out, d_elevon,
// d_thrust are this function at every trimmed point).
class TrimSensitivityAt : public testing::TestWithParam<std::pair<double, double>> {};

TEST_P(TrimSensitivityAt, MatchesCentralDifferencesOfReSolvedTrims) {
  const double V = GetParam().first, pitch = deg_to_rad(GetParam().second);
  const TrimOptions o;
  const TrimPoint p = trim_point(model::Vehicle{}, V, pitch, o);
  ASSERT_EQ(p.status, TrimStatus::kTrimmed);
  const auto d = trim_sensitivity(model::Vehicle{}, V, pitch, trim_variables(model::Vehicle{}, V, p));
  for (const std::string_view key : {"m", "S", "CLa", "Cma", "alpha_0", "T_cap", "V_zero"}) {
    const auto [j, h, plus, minus] = perturbed(key);
    const TrimPoint a = trim_point(plus, V, pitch, o), b = trim_point(minus, V, pitch, o);
    ASSERT_EQ(a.status, TrimStatus::kTrimmed);
    ASSERT_EQ(b.status, TrimStatus::kTrimmed);
    // Trims are polished to |R| < 1e-6 N: variables to about 1e-6 / |dR/dy|.
    const double floor = 1e-7 / h;
    EXPECT_NEAR(d[0][j], (a.alpha_out - b.alpha_out) / (2 * h), 0.01 * std::abs(d[0][j]) + floor) << key;
    EXPECT_NEAR(d[1][j], (a.elevon - b.elevon) / (2 * h), 0.01 * std::abs(d[1][j]) + floor) << key;
    EXPECT_NEAR(d[2][j], (a.thrust - b.thrust) / (2 * h), 0.01 * std::abs(d[2][j]) + floor) << key;
  }
}

INSTANTIATE_TEST_SUITE_P(CorridorSensitivity, TrimSensitivityAt,
                         testing::Values(std::pair{15.0, -60.0}, std::pair{20.0, -90.0}, std::pair{22.0, -80.0},
                                         std::pair{10.0, -40.0}, std::pair{2.0, -20.0}, std::pair{6.0, -10.0}));

}  // namespace
}  // namespace tailsweep::engine
