// write_synthetic_file OUT.h5: writes a small sweep file (2 designs, 5
// pitches x 7 airspeeds) with a plausible synthetic envelope through
// SweepWriter, for the Python reader test (tests/tools/test_envelope_file.py)
// and the plot script. Needs no engine: trims and envelopes are made up here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/sweep_file.hpp"

namespace {

using tailsweep::engine::Envelope;
using tailsweep::engine::TrimPoint;
using tailsweep::engine::TrimStatus;
using tailsweep::model::deg_to_rad;
using tailsweep::model::kGravity;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Trimmable airspeeds of a pitch row, m/s: roughly the reference vehicle's
/// corridor (hover at theta = 0 up to ~12 m/s, level flight at -90 degree
/// from ~11 m/s), a heavier design (1) has a narrower one.
bool trims(double pitch_deg, double airspeed_mps, std::size_t design) {
  const double s = -pitch_deg / 90.0;
  const double low = std::max(0.0, 20.0 * s - 4.0) + 1.5 * static_cast<double>(design);
  const double high = 10.0 + 15.0 * s - 2.0 * static_cast<double>(design);
  return airspeed_mps >= low && airspeed_mps <= high;
}

TrimPoint synthetic_trim(double pitch_deg, double airspeed_mps, double mass_kg, bool trimmed,
                         bool near_boundary) {
  TrimPoint point;
  if (!trimmed) {
    point.alpha_out = point.alpha_in = point.elevon = point.thrust = point.flight_path = kNaN;
    point.residual = near_boundary ? 1e-3 : 0.5;
    point.iterations = 60;
    point.status = near_boundary ? TrimStatus::kUndecided : TrimStatus::kNoTrim;
    return point;
  }
  const double alpha_deg = std::clamp((pitch_deg + 90.0) * (1.0 - airspeed_mps / 40.0), -90.0, 90.0);
  const double c = std::cos(deg_to_rad(pitch_deg));
  point.alpha_out = deg_to_rad(alpha_deg);
  point.alpha_in = deg_to_rad(alpha_deg * (0.3 + 0.02 * airspeed_mps));
  point.elevon = deg_to_rad(-5.0 + 0.4 * airspeed_mps - 0.05 * (pitch_deg + 90.0));
  point.thrust = mass_kg * kGravity * (0.35 + 0.65 * c * c) + 0.01 * airspeed_mps * airspeed_mps;
  point.flight_path = deg_to_rad(pitch_deg + 90.0 - alpha_deg);
  point.residual = 1e-14;
  point.iterations = 6;
  point.status = TrimStatus::kTrimmed;
  return point;
}

/// Envelope of a [pitch][airspeed] trimmed grid as engine::extract_envelope
/// defines it: per-row extremes and run counts, and a closed boundary up the
/// v_min side and back down the v_max side. Pitch in degree, the grid's unit.
Envelope envelope_of(const std::vector<std::vector<bool>>& trimmed, const std::vector<double>& pitch_deg,
                     const std::vector<double>& airspeed) {
  Envelope e;
  std::vector<std::size_t> rows;
  for (std::size_t p = 0; p < pitch_deg.size(); ++p) {
    double low = kNaN;
    double high = kNaN;
    std::int32_t runs = 0;
    for (std::size_t a = 0; a < airspeed.size(); ++a) {
      if (!trimmed[p][a]) continue;
      if (std::isnan(low)) low = airspeed[a];
      high = airspeed[a];
      if (a == 0 || !trimmed[p][a - 1]) ++runs;
    }
    e.v_min.push_back(low);
    e.v_max.push_back(high);
    e.intervals.push_back(runs);
    if (runs > 0) rows.push_back(p);
  }
  for (std::size_t p : rows) {
    e.boundary_pitch.push_back(pitch_deg[p]);
    e.boundary_airspeed.push_back(e.v_min[p]);
  }
  for (auto p = rows.rbegin(); p != rows.rend(); ++p) {
    e.boundary_pitch.push_back(pitch_deg[*p]);
    e.boundary_airspeed.push_back(e.v_max[*p]);
  }
  if (!rows.empty()) {
    e.boundary_pitch.push_back(e.boundary_pitch.front());
    e.boundary_airspeed.push_back(e.boundary_airspeed.front());
  }
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.h5\n", argv[0]);
    return 2;
  }
  namespace outputs = tailsweep::outputs;
  outputs::DesignTable designs;
  designs.count = 2;
  designs.names = {"m", "T_cap"};
  designs.units = {"kg", "N"};
  designs.values = {{0.87, 1.05}, {6.25, 6.25}};
  outputs::StaticAxes axes;
  axes.pitch_deg = {-100.0, -72.5, -45.0, -17.5, 10.0};
  for (int a = 0; a < 7; ++a) axes.airspeed_mps.push_back(26.0 * a / 6.0);
  const std::size_t n_pitch = axes.pitch_deg.size();
  const std::size_t n_airspeed = axes.airspeed_mps.size();

  try {
    outputs::SweepWriter writer(argv[1], designs, axes, 4);
    std::vector<std::thread> workers;
    for (std::size_t d = 0; d < designs.count; ++d) {
      workers.emplace_back([&, d] {
        std::vector<std::vector<bool>> trimmed(n_pitch, std::vector<bool>(n_airspeed));
        for (std::size_t a = 0; a < n_airspeed; ++a) {
          std::vector<TrimPoint> column;
          for (std::size_t p = 0; p < n_pitch; ++p) {
            const double pitch = axes.pitch_deg[p];
            const double v = axes.airspeed_mps[a];
            trimmed[p][a] = trims(pitch, v, d);
            const bool near = trims(pitch, v - 1.5, d) || trims(pitch, v + 1.5, d);
            column.push_back(synthetic_trim(pitch, v, designs.values[0][d], trimmed[p][a], near));
          }
          // Design 1 leaves its fastest column unrun: those points keep the fill values.
          if (!(d == 1 && a + 1 == n_airspeed)) writer.submit_static_column(d, a, std::move(column));
        }
        writer.submit_envelope(d, envelope_of(trimmed, axes.pitch_deg, axes.airspeed_mps));
      });
    }
    for (std::thread& worker : workers) worker.join();

    outputs::RunInfo info;
    info.title = "synthetic static envelope (tests/outputs/write_synthetic_file.cpp)";
    info.source = "tailsweep write_synthetic_file";
    info.spec_json = R"({"static": {"pitch_deg": [-100, 10, 5], "airspeed_mps": [0, 26, 7]}})";
    info.vehicle_json = R"({"m": 0.87, "T_cap": 6.25})";
    info.build = "test build";
    info.host = "localhost";
    info.started = "2024-01-01T00:00:00Z";
    info.finished = "2024-01-01T00:00:01Z";
    info.seed = 1;
    info.threads = 2;
    info.wall_s = 1.0;
    info.job_counts = {{"ok", 13}};  // 14 columns, one left unrun
    writer.finish(info);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_synthetic_file: %s\n", e.what());
    return 1;
  }
  return 0;
}
