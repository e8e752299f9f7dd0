// Spec parsing and checking: every key is known, typed and in range before
// any work starts; messages name the key as a JSON path.
#include "tailsweep/jobs/spec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <variant>

#include "design_spec.hpp"
#include "json_checks.hpp"
#include "sensitivity_spec.hpp"
#include "sobol_outputs.hpp"
#include "tailsweep/model/json_file.hpp"
#include "tailsweep/model/units.hpp"
#include "transition_spec.hpp"

namespace tailsweep::jobs {
namespace {

using internal::axis_values;
using internal::check_keys;
using internal::fail;
using internal::integer;
using internal::number;
using internal::path;
using Json = nlohmann::ordered_json;

/// Most designs, and most transition cases (designs x cases per design).
constexpr double kMaxDesigns = 1e8, kMaxCases = internal::kMaxTransitionCases;

/// Refuses, before any axis or design is made, a design count, a grid or a
/// number of transition cases beyond the limits (counted in double: no
/// overflow). `combine` is read as written; parse_designs checks it.
void check_sizes(const Json& j, const Json& axes, bool has_static, std::size_t cases_per_design,
                 const SpecOptions& o) {
  const std::string combine = j.contains("combine") && j["combine"].is_string() ? j["combine"].get<std::string>() : "";
  double designs = combine == "zip" ? 0 : 1;
  for (const auto& [key, value] : axes.items()) {
    if (key == "airspeed" || key == "pitch") continue;
    const auto n = static_cast<double>(internal::axis_size(value, "axes." + key));
    designs = combine == "zip" ? n : combine == "one_at_a_time" ? designs + n : designs * n;
  }
  if (designs == 0 || j.contains("sampling")) designs = 1;  // sampling bounds its own count
  std::ostringstream m;
  m << std::fixed << std::setprecision(0);
  if (designs > kMaxDesigns) {
    m << "the design axes give " << designs << " designs, more than " << kMaxDesigns;
    fail("axes", m.str());
  }
  if (designs * static_cast<double>(cases_per_design) > kMaxCases) {
    m << designs * static_cast<double>(cases_per_design) << " transition cases (" << designs << " design(s) x "
      << cases_per_design << "), more than " << kMaxCases;
    fail("transitions", m.str());
  }
  if (!has_static) return;
  const double points = designs * static_cast<double>(internal::axis_size(axes["airspeed"], "axes.airspeed")) *
                        static_cast<double>(internal::axis_size(axes["pitch"], "axes.pitch"));
  if (!o.allow_large && points > static_cast<double>(o.max_points)) {
    m << "the grid has " << points << " points, more than " << o.max_points
      << "; pass --allow-large to run it anyway";
    fail("axes", m.str());
  }
}

model::Vehicle parse_vehicle(const Json& j, const SpecOptions& o) {
  if (!j.is_object()) fail("vehicle", "must be an object: {\"file\": PATH, SYMBOL: VALUE, ...}");
  model::Vehicle v;
  Json overrides = Json::object();
  for (const auto& [key, value] : j.items()) {
    if (key != "file") overrides[key] = value;
  }
  if (j.contains("file")) {
    if (!j["file"].is_string()) fail("vehicle.file", "must be a path string");
    std::filesystem::path p = j["file"].get<std::string>();
    if (p.is_relative()) p = o.base_dir / p;
    try {
      v = model::load_vehicle(p.string());
    } catch (const std::exception& e) {
      fail("vehicle.file", e.what());
    }
  }
  return model::vehicle_from_json(nlohmann::json::parse(overrides.dump()), v, "spec: vehicle");
}

/// The numeric keys of `trim` and the option each sets.
constexpr std::array<std::pair<const char*, int engine::TrimOptions::*>, 7> kTrimIntegers{{
    {"max_tries", &engine::TrimOptions::max_tries},
    {"no_trim_tries", &engine::TrimOptions::no_trim_tries},
    {"newton_max_iterations", &engine::TrimOptions::newton_max_iterations},
    {"curve_alpha_samples", &engine::TrimOptions::curve_alpha_samples},
    {"curve_thrust_samples", &engine::TrimOptions::curve_thrust_samples},
    {"paper_max_evaluations", &engine::TrimOptions::paper_max_evaluations},
    {"paper_population", &engine::TrimOptions::paper_population},
}};
constexpr std::array<std::pair<const char*, double engine::TrimOptions::*>, 4> kTrimNumbers{{
    {"trim_threshold", &engine::TrimOptions::trim_threshold},
    {"no_trim_threshold", &engine::TrimOptions::no_trim_threshold},
    {"polish_tolerance", &engine::TrimOptions::polish_tolerance},
    {"time_limit", &engine::TrimOptions::time_limit_s},
}};

void parse_trim(const Json& j, engine::TrimOptions& t) {
  const std::string w = "trim";
  if (!j.is_object()) fail(w, "must be an object");
  std::vector<std::string> keys{"method"};
  for (const auto& [key, field] : kTrimIntegers) keys.emplace_back(key);
  for (const auto& [key, field] : kTrimNumbers) keys.emplace_back(key);
  check_keys(j, w, keys);
  if (j.contains("method")) {
    const Json& m = j["method"];
    const auto method = m.is_string() ? parse_enum<engine::TrimMethod>(m.get<std::string>()) : std::nullopt;
    if (!method) fail(path(w, "method"), m.dump() + ": must be \"fast\" or \"paper\"");
    t.method = *method;
  }
  for (const auto& [key, field] : kTrimIntegers) {
    if (!j.contains(key)) continue;
    const long long x = integer(j[key], path(w, key));
    if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) fail(path(w, key), "out of range");
    t.*field = static_cast<int>(x);
  }
  for (const auto& [key, field] : kTrimNumbers)
    if (j.contains(key)) t.*field = number(j[key], path(w, key));
  if (const std::string e = t.validate(); !e.empty()) throw std::invalid_argument("spec: " + e);
}

/// A Saltelli design needs results to apportion and the switch that writes
/// /sensitivities: the static grid's pitch rows of the corridor widths
/// (docs/analysis.md, "Sobol indices") or a forward_J1 transition.
void check_saltelli(const Spec& s) {
  if (s.sensitivity_parameters.empty())
    fail("sensitivities", "sampling.method \"saltelli\" writes its Sobol indices to /sensitivities: set "
                          "\"sensitivities\" (true or a list of parameter symbols)");
  if (s.has_static())
    for (const double pitch : internal::kSobolPitchDeg)
      if (internal::pitch_row(s, pitch) == s.pitch_rad.size())
        fail("axes.pitch", "sampling.method \"saltelli\" apportions the corridor widths at -45 and -90 degree: "
                           "the pitch axis must hold both rows (it lacks " +
                               std::to_string(static_cast<int>(pitch)) + ")");
  if (!s.has_static() && internal::forward_j1(s) == s.transitions.size())
    fail("transitions", "sampling.method \"saltelli\" without a static grid needs a forward_J1 transition "
                        "(its t_f and largest altitude loss are apportioned)");
}

}  // namespace

std::size_t Spec::point_count() const { return design_count() * pitch_rad.size() * airspeed_mps.size(); }

model::Vehicle Spec::design_vehicle(std::size_t d) const {
  model::Vehicle v = base_vehicle;
  for (std::size_t k = 0; k < designs.parameters.size(); ++k)
    model::set_file_value(v, *designs.parameters[k], designs.values[k][d], "spec: axes");
  return v;
}

Spec parse_spec(const Json& j, const SpecOptions& o) {
  if (!j.is_object()) fail("(top level)", "a spec must be a JSON object");
  check_keys(j, "", {"title", "seed", "vehicle", "axes", "combine", "sampling", "trim", "transitions",
                     "sensitivities", "boundary_only"});
  Spec s;
  s.source = j;
  if (j.contains("title")) {
    if (!j["title"].is_string()) fail("title", "must be a string");
    s.title = j["title"].get<std::string>();
  }
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned() && !(j["seed"].is_number_integer() && j["seed"].get<long long>() >= 0))
      fail("seed", j["seed"].dump() + ": must be an integer >= 0");
    s.seed = j["seed"].get<std::uint64_t>();
  }
  s.trim.seed = s.seed;
  if (j.contains("vehicle")) s.base_vehicle = parse_vehicle(j["vehicle"], o);
  if (j.contains("trim")) parse_trim(j["trim"], s.trim);
  s.trim.seed = s.seed;
  if (j.contains("sensitivities")) {
    const internal::SensitivitySwitch sw = internal::parse_sensitivities(j["sensitivities"]);
    s.sensitivity_parameters = sw.parameters;
    s.sensitivity_grid = sw.grid;
  }

  if (j.contains("transitions")) s.transitions = internal::parse_transitions(j["transitions"], s.trim);
  const bool has_transitions = !s.transitions.empty();
  if (!j.contains("axes") && !has_transitions)
    fail("axes", "missing: give axes.airspeed and axes.pitch, or transitions");
  const Json axes = j.contains("axes") ? j["axes"] : Json::object();
  if (!axes.is_object()) fail("axes", "must be an object of axes");
  std::vector<std::string> allowed{"airspeed", "pitch"};
  for (const auto& p : model::parameter_table()) allowed.emplace_back(p.key);
  check_keys(axes, "axes", allowed);
  const bool has_static = axes.contains("airspeed") || axes.contains("pitch") || !has_transitions;
  if (has_static)
    for (const char* k : {"airspeed", "pitch"})
      if (!axes.contains(k)) fail(std::string("axes.") + k, "missing (the static grid needs airspeed and pitch)");
  if (j.contains("boundary_only")) {
    if (!j["boundary_only"].is_boolean()) fail("boundary_only", j["boundary_only"].dump() + ": must be true or false");
    s.boundary_only = j["boundary_only"].get<bool>();
    if (s.boundary_only && !has_static)
      fail("boundary_only", "true needs the static axes: give axes.airspeed (the airspeeds each pitch row is "
                            "searched at) and axes.pitch (the rows)");
    s.trim.no_trim_residual = !s.boundary_only;  // no grid stores it
  }
  if (s.sensitivity_grid && (!has_static || s.boundary_only))
    fail("sensitivities.grid", "true needs the static grid of a full run: give axes.airspeed and axes.pitch, "
                               "without boundary_only");
  check_sizes(j, axes, has_static, s.transitions.size(), o);
  if (has_static) {
    s.airspeed_mps = axis_values(axes["airspeed"], "axes.airspeed");
    if (s.airspeed_mps.front() < 0) fail("axes.airspeed", "airspeeds must be >= 0 m/s");
    for (double p : axis_values(axes["pitch"], "axes.pitch")) {
      if (p < -180 || p > 180) fail("axes.pitch", "pitch must lie in [-180, 180] degree");
      s.pitch_rad.push_back(model::deg_to_rad(p));
    }
  }
  const DesignGenerator generator = internal::parse_designs(j, s.base_vehicle, s.seed);
  const std::size_t n_designs = std::visit([](const auto& g) { return g.count(); }, generator);
  const double points = static_cast<double>(n_designs) * static_cast<double>(s.pitch_rad.size()) *
                        static_cast<double>(s.airspeed_mps.size());
  if (!o.allow_large && points > static_cast<double>(o.max_points)) {
    std::ostringstream m;
    m << "the grid has " << points << " points, more than " << o.max_points
      << "; pass --allow-large to run it anyway";
    fail("axes", m.str());
  }
  s.designs = std::visit([&](const auto& g) { return g.generate(s.base_vehicle); }, generator);
  if (s.designs.saltelli_rows > 0) check_saltelli(s);
  if (static_cast<double>(s.transition_count()) > kMaxCases)  // random designs times the cases
    fail("transitions", std::to_string(s.transition_count()) + " transition cases (designs x cases), more than " +
                            std::to_string(static_cast<long long>(kMaxCases)));
  return s;
}

Spec load_spec(const std::filesystem::path& file, SpecOptions options) {
  const Json j = model::read_json_file(file.string(), "spec");
  options.base_dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  return parse_spec(j, options);
}

}  // namespace tailsweep::jobs
