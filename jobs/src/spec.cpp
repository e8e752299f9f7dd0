// Spec parsing and checking: every key is known, typed and in range before
// any work starts; messages name the key as a JSON path.
#include "tailsweep/jobs/spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "json_checks.hpp"
#include "tailsweep/model/units.hpp"
#include "transition_spec.hpp"

namespace tailsweep::jobs {
namespace {

using internal::check_keys;
using internal::fail;
using internal::integer;
using internal::number;
using internal::path;
using Json = nlohmann::ordered_json;

/// Axis values: a non-empty list, {start, stop, num} or {start, stop, step}.
std::vector<double> axis_values(const Json& j, const std::string& key) {
  std::vector<double> v;
  if (j.is_array()) {
    if (j.empty()) fail(key, "empty axis: give at least one value");
    for (std::size_t i = 0; i < j.size(); ++i) v.push_back(number(j[i], key + "[" + std::to_string(i) + "]"));
  } else if (j.is_object()) {
    check_keys(j, key, {"start", "stop", "num", "step"});
    if (!j.contains("start")) fail(key + ".start", "missing (an axis object needs start, stop and num or step)");
    if (!j.contains("stop")) fail(key + ".stop", "missing (an axis object needs start, stop and num or step)");
    const double start = number(j["start"], key + ".start");
    const double stop = number(j["stop"], key + ".stop");
    if (j.contains("num") == j.contains("step")) fail(key, "give exactly one of num and step");
    if (j.contains("num")) {
      const long long n = integer(j["num"], key + ".num");
      if (n <= 0) fail(key + ".num", std::to_string(n) + ": must be an integer >= 1");
      if (n > 100'000'000) fail(key + ".num", std::to_string(n) + ": must be <= 100000000");
      if (n == 1 && start != stop) fail(key + ".num", "1 needs start == stop");
      for (long long i = 0; i < n; ++i)
        v.push_back(n == 1 ? start : start + (stop - start) * static_cast<double>(i) / static_cast<double>(n - 1));
    } else {
      const double step = number(j["step"], key + ".step");
      if (!(step > 0)) fail(key + ".step", "must be > 0");
      if (stop < start) fail(key + ".stop", "must be >= start with a step");
      const double n = std::floor((stop - start) / step * (1 + 1e-12)) + 1;
      if (n > 1e8) fail(key + ".step", "gives more than 100000000 values");
      for (long long i = 0; i < static_cast<long long>(n); ++i) v.push_back(start + step * static_cast<double>(i));
    }
  } else {
    fail(key, "must be a list of numbers or an object {start, stop, num|step}");
  }
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) fail(key, "values must be strictly increasing");
  return v;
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

void parse_trim(const Json& j, engine::TrimOptions& t) {
  const std::string w = "trim";
  if (!j.is_object()) fail(w, "must be an object");
  check_keys(j, w, {"method", "max_tries", "no_trim_tries", "trim_threshold", "no_trim_threshold", "polish_tolerance",
                    "newton_max_iterations", "curve_alpha_samples", "curve_thrust_samples",
                    "paper_max_evaluations", "paper_population"});
  if (j.contains("method")) {
    const Json& m = j["method"];
    if (!m.is_string() || (m != "fast" && m != "paper"))
      fail(path(w, "method"), m.dump() + ": must be \"fast\" or \"paper\"");
    t.method = m == "paper" ? engine::TrimMethod::kPaper : engine::TrimMethod::kFast;
  }
  const auto as_int = [&](const char* k, int& out) {
    if (j.contains(k)) {
      const long long x = integer(j[k], path(w, k));
      if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
        fail(path(w, k), "out of range");
      out = static_cast<int>(x);
    }
  };
  const auto as_double = [&](const char* k, double& out) {
    if (j.contains(k)) out = number(j[k], path(w, k));
  };
  as_int("max_tries", t.max_tries);
  as_int("no_trim_tries", t.no_trim_tries);
  as_double("trim_threshold", t.trim_threshold);
  as_double("no_trim_threshold", t.no_trim_threshold);
  as_double("polish_tolerance", t.polish_tolerance);
  as_int("newton_max_iterations", t.newton_max_iterations);
  as_int("curve_alpha_samples", t.curve_alpha_samples);
  as_int("curve_thrust_samples", t.curve_thrust_samples);
  as_int("paper_max_evaluations", t.paper_max_evaluations);
  as_int("paper_population", t.paper_population);
  if (const std::string e = t.validate(); !e.empty()) throw std::invalid_argument("spec: " + e);
}

}  // namespace

std::size_t Spec::design_count() const {
  std::size_t n = 1;
  switch (combine) {
    case Combine::kProduct:
      for (const auto& a : design_axes) n *= a.values.size();
      break;
    case Combine::kZip:
      if (!design_axes.empty()) n = design_axes.front().values.size();
      break;
    case Combine::kOneAtATime:  // the base vehicle, then every value alone
      for (const auto& a : design_axes) n += a.values.size();
      break;
  }
  return n;
}

std::size_t Spec::point_count() const { return design_count() * pitch_rad.size() * airspeed_mps.size(); }

double Spec::design_value(std::size_t k, std::size_t d) const {
  const ParameterAxis& axis = design_axes[k];
  switch (combine) {
    case Combine::kZip:
      return axis.values[d];
    case Combine::kOneAtATime: {
      std::size_t first = 1;  // design 0 is the base vehicle
      for (std::size_t i = 0; i < k; ++i) first += design_axes[i].values.size();
      if (d >= first && d < first + axis.values.size()) return axis.values[d - first];
      return model::get_file_value(base_vehicle, *axis.parameter);
    }
    case Combine::kProduct:
      break;
  }
  std::size_t stride = 1;
  for (std::size_t i = k + 1; i < design_axes.size(); ++i) stride *= design_axes[i].values.size();
  return axis.values[(d / stride) % axis.values.size()];
}

model::Vehicle Spec::design_vehicle(std::size_t d) const {
  model::Vehicle v = base_vehicle;
  for (std::size_t k = 0; k < design_axes.size(); ++k)
    model::set_file_value(v, *design_axes[k].parameter, design_value(k, d), "spec: axes");
  return v;
}

Spec parse_spec(const Json& j, const SpecOptions& o) {
  if (!j.is_object()) fail("(top level)", "a spec must be a JSON object");
  check_keys(j, "", {"title", "seed", "vehicle", "axes", "combine", "sampling", "trim", "transitions"});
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

  if (j.contains("transitions")) s.transitions = internal::parse_transitions(j["transitions"], s.seed);
  const bool has_transitions = !s.transitions.empty();
  if (!j.contains("axes") && !has_transitions)
    fail("axes", "missing: give axes.airspeed and axes.pitch, or transitions");
  const Json axes = j.contains("axes") ? j["axes"] : Json::object();
  if (!axes.is_object()) fail("axes", "must be an object of axes");
  std::vector<std::string> allowed{"airspeed", "pitch"};
  for (const auto& p : model::parameter_table()) allowed.emplace_back(p.key);
  check_keys(axes, "axes", allowed);
  const bool has_static = axes.contains("airspeed") || axes.contains("pitch") || !has_transitions;
  if (has_static) {
    for (const char* k : {"airspeed", "pitch"})
      if (!axes.contains(k)) fail(std::string("axes.") + k, "missing (the static grid needs airspeed and pitch)");
    s.airspeed_mps = axis_values(axes["airspeed"], "axes.airspeed");
    if (s.airspeed_mps.front() < 0) fail("axes.airspeed", "airspeeds must be >= 0 m/s");
    for (double p : axis_values(axes["pitch"], "axes.pitch")) {
      if (p < -180 || p > 180) fail("axes.pitch", "pitch must lie in [-180, 180] degree");
      s.pitch_rad.push_back(model::deg_to_rad(p));
    }
  }
  for (const auto& [key, value] : axes.items()) {
    if (key == "airspeed" || key == "pitch") continue;
    ParameterAxis a{model::find_parameter(key), axis_values(value, "axes." + key)};
    model::Vehicle probe = s.base_vehicle;
    for (double x : a.values) model::set_file_value(probe, *a.parameter, x, "spec: axes");
    s.design_axes.push_back(std::move(a));
  }
  if (j.contains("combine")) {
    const Json& c = j["combine"];
    if (c == "product") s.combine = Combine::kProduct;
    else if (c == "zip") s.combine = Combine::kZip;
    else if (c == "one_at_a_time") s.combine = Combine::kOneAtATime;
    else fail("combine", c.dump() + ": accepted: \"product\", \"zip\", \"one_at_a_time\"");
  }
  if (j.contains("sampling")) {
    if (!s.design_axes.empty() || j.contains("combine"))
      fail("sampling", "random designs replace the design axes: give either sampling or parameter axes/combine");
    s.design_axes = internal::random_designs(j["sampling"], s.seed, s.base_vehicle);
    s.combine = Combine::kZip;
  }
  if (s.combine == Combine::kZip)
    for (const ParameterAxis& a : s.design_axes)
      if (a.values.size() != s.design_axes.front().values.size())
        fail("axes." + std::string(a.parameter->key),
             std::to_string(a.values.size()) + " values, but zipped axes need equal lengths (axes." +
                 std::string(s.design_axes.front().parameter->key) + " has " +
                 std::to_string(s.design_axes.front().values.size()) + ")");
  const double points = static_cast<double>(s.design_count()) * static_cast<double>(s.pitch_rad.size()) *
                        static_cast<double>(s.airspeed_mps.size());
  if (!o.allow_large && points > static_cast<double>(o.max_points)) {
    std::ostringstream m;
    m << "the grid has " << points << " points, more than " << o.max_points
      << "; pass --allow-large to run it anyway";
    fail("axes", m.str());
  }
  return s;
}

Spec load_spec(const std::filesystem::path& file, SpecOptions options) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("spec: cannot open '" + file.string() + "'");
  Json j;
  try {
    j = Json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument("spec: '" + file.string() + "' is not valid JSON: " + e.what());
  }
  options.base_dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  return parse_spec(j, options);
}

}  // namespace tailsweep::jobs
