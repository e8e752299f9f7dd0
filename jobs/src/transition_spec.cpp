// Transition groups of a spec: every key checked, lists multiplied out into
// cases, each case's options validated before any work.
#include "transition_spec.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "tailsweep/model/units.hpp"

namespace tailsweep::jobs::internal {
namespace {

using engine::Objective;

const std::vector<std::string> kGroupKeys{
    "objective", "actuator", "initial", "final_airspeed", "climb_speed", "altitude_gain", "intervals",
    "coarse_intervals", "u0", "w0", "q0", "x0", "z0", "theta0",
    "substeps", "weights", "pitch_min", "pitch_max", "hover_pitch_limit", "max_iterations", "time_limit",
    "tolerance", "target_tolerance", "hard_terminal", "barrier", "barrier_weight", "starts",
    "optimality_tolerance", "solver", "seeding"};

/// Combinations of a group's lists (actuator, initial state, targets) per
/// seed group at most: a larger group is cut into blocks of this many, so
/// that one job never holds an unbounded share of a sweep.
constexpr std::size_t kSeedBlock = 256;

/// A value or a non-empty list of values, as a list.
std::vector<Json> as_list(const Json& j, const std::string& key) {
  if (!j.is_array()) return {j};
  if (j.empty()) fail(key, "empty list");
  return std::vector<Json>(j.begin(), j.end());
}

std::vector<double> numbers(const Json& j, const std::string& key) {
  std::vector<double> out;
  for (const Json& x : as_list(j, key)) out.push_back(number(x, key));
  return out;
}

std::string names(auto const& list) {
  std::string s;
  for (const auto& n : list) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

/// Initial states: one [u, w, q, x, z, theta] (m/s, m/s, deg/s, m, m, deg)
/// or a list of them.
std::vector<model::State<double>> initial_states(const Json& j, const std::string& key) {
  const bool single = j.is_array() && !j.empty() && j[0].is_number();
  std::vector<model::State<double>> out;
  const Json list = single ? Json::array({j}) : j;
  if (!list.is_array() || list.empty()) fail(key, "must be [u, w, q, x, z, theta] or a list of them");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string k = key + (single ? "" : "[" + std::to_string(i) + "]");
    const Json& s = list[i];
    if (!s.is_array() || s.size() != 6)
      fail(k, s.dump() + ": an initial state has 6 components [u, w, q, x, z, theta] "
                         "(m/s, m/s, deg/s, m, m, deg)");
    model::State<double> x;
    for (int c = 0; c < 6; ++c) x[c] = number(s[c], k + "[" + std::to_string(c) + "]");
    x[model::kQ] = model::deg_to_rad(x[model::kQ]);
    x[model::kTheta] = model::deg_to_rad(x[model::kTheta]);
    out.push_back(x);
  }
  return out;
}

engine::ObjectiveWeights weights(const Json& j, const std::string& key, Objective o) {
  if (!j.is_object()) fail(key, "must be an object {terminal, time, altitude, smoothness, effort, accel, pitch_accel}");
  check_keys(j, key, {"terminal", "time", "altitude", "smoothness", "effort", "accel", "pitch_accel"});
  engine::ObjectiveWeights w = engine::default_weights(o);
  if (j.contains("terminal")) {
    const Json& t = j["terminal"];
    if (!t.is_array() || t.size() != 6) fail(key + ".terminal", "must be 6 weights on [u, w, q, x, z, theta]");
    for (int c = 0; c < 6; ++c) w.terminal[c] = number(t[c], key + ".terminal[" + std::to_string(c) + "]");
  }
  for (auto [name, field] : {std::pair{"time", &w.time}, {"altitude", &w.altitude}, {"smoothness", &w.smoothness},
                             {"effort", &w.effort}, {"accel", &w.accel}, {"pitch_accel", &w.pitch_accel}})
    if (j.contains(name)) *field = number(j[name], key + "." + name);
  return w;
}

/// Axes over single initial-state components ("u0": [...], "theta0": ...,
/// file units: m/s, deg/s, m, deg) replace that component of every start,
/// multiplying the starts out.
std::vector<model::State<double>> with_component_axes(const Json& g, const std::string& key,
                                                      std::vector<model::State<double>> starts) {
  constexpr std::array<const char*, 6> kNames{"u0", "w0", "q0", "x0", "z0", "theta0"};
  for (int c = 0; c < 6; ++c) {
    if (!g.contains(kNames[c])) continue;
    const bool angle = c == model::kQ || c == model::kTheta;
    std::vector<model::State<double>> out;
    for (const auto& s : starts)
      for (double x : numbers(g[kNames[c]], key + "." + kNames[c])) {
        model::State<double> t = s;
        t[c] = angle ? model::deg_to_rad(x) : x;
        out.push_back(t);
      }
    starts = std::move(out);
  }
  return starts;
}

/// The objective's target option in file units (m/s or m); NaN if it has none.
double target_value(const engine::TransitionOptions& o) {
  switch (engine::objective_info(o.objective).target) {
    case engine::TargetKind::kFinalAirspeed: return o.final_airspeed;
    case engine::TargetKind::kClimbSpeed: return o.climb_speed;
    case engine::TargetKind::kAltitudeGain: return o.altitude_gain;
    case engine::TargetKind::kNone: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// The seed groups of one transition group's cases out[first, ...): the
/// cases of objective k are out[first + k * combinations + i], i over the
/// product of (actuator, initial state, final airspeed, climb speed,
/// altitude gain), the initial states themselves the product of the
/// `initial` list (`n_given` entries) and the component axes u0 ... theta0.
/// A seed group is a block of kSeedBlock combinations i with every
/// objective. Siblings: the same combination, another objective of the
/// same direction and the same initial state. Neighbours: the same
/// objective and combination but for the initial state, one step away
/// along one axis of initial states (the `initial` list in its order
/// counting as one axis).
void link_seed_group(const Json& g, std::size_t n_given, std::size_t first, std::size_t combinations,
                     const std::array<std::size_t, 3>& target_sizes, std::vector<TransitionCaseSpec>& out) {
  const std::size_t next_group = first == 0 ? 0 : out[first - 1].seed_group + 1;
  const Seeding seeding = out.back().seeding;
  if (seeding == Seeding::kNone) {
    for (std::size_t c = first; c < out.size(); ++c) out[c].seed_group = next_group + (c - first);
    return;
  }
  const std::size_t n_objectives = (out.size() - first) / combinations;
  // Initial-state axes, slowest first: the list, then u0 ... theta0.
  std::vector<std::size_t> axes{n_given};
  for (const char* c : {"u0", "w0", "q0", "x0", "z0", "theta0"})
    if (g.contains(c)) axes.push_back(g[c].is_array() ? g[c].size() : 1);
  const std::size_t n_states = product_size(axes);
  const std::size_t stride = target_sizes[0] * target_sizes[1] * target_sizes[2];  // of the state in i
  const bool siblings = seeding != Seeding::kNeighbours, neighbours = seeding != Seeding::kSiblings;
  for (std::size_t k = 0; k < n_objectives; ++k)
    for (std::size_t i = 0; i < combinations; ++i) {
      TransitionCaseSpec& c = out[first + k * combinations + i];
      const std::size_t block = i / kSeedBlock;
      c.seed_group = next_group + block;
      const auto same_block = [&](std::size_t j) { return j / kSeedBlock == block; };
      if (siblings)
        for (std::size_t m = 0; m < n_objectives; ++m) {
          const TransitionCaseSpec& s = out[first + m * combinations + i];
          if (m != k && engine::objective_info(s.options.objective).direction ==
                            engine::objective_info(c.options.objective).direction &&
              s.options.initial == c.options.initial)
            c.siblings.push_back(first + m * combinations + i);
        }
      if (!neighbours) continue;
      const std::size_t state = (i / stride) % n_states;
      std::size_t axis_stride = n_states;
      for (std::size_t a : axes) {
        axis_stride /= a;
        const std::size_t digit = state / axis_stride % a;
        for (const bool up : {false, true}) {
          if (up ? digit + 1 >= a : digit == 0) continue;
          const std::size_t j = up ? i + axis_stride * stride : i - axis_stride * stride;
          if (same_block(j)) c.neighbours.push_back(first + k * combinations + j);
        }
      }
    }
}

void parse_group(const Json& g, const std::string& key, const engine::TrimOptions& trim,
                 std::vector<TransitionCaseSpec>& out) {
  if (!g.is_object()) fail(key, "a transition group must be an object");
  check_keys(g, key, kGroupKeys);
  if (!g.contains("objective")) fail(key + ".objective", "missing; accepted: " + names(enum_names<Objective>()));
  std::vector<Objective> objectives;
  for (const Json& x : as_list(g["objective"], key + ".objective")) {
    const auto o = x.is_string() ? parse_enum<Objective>(x.get<std::string>()) : std::nullopt;
    if (!o) fail(key + ".objective", x.dump() + ": unknown objective; accepted: " + names(enum_names<Objective>()));
    objectives.push_back(*o);
  }
  std::vector<model::ActuatorMode> modes{model::ActuatorMode::kLag};
  if (g.contains("actuator")) {
    modes.clear();
    for (const Json& x : as_list(g["actuator"], key + ".actuator")) {
      const auto m = x.is_string() ? parse_enum<model::ActuatorMode>(x.get<std::string>()) : std::nullopt;
      if (!m) fail(key + ".actuator", x.dump() + ": unknown actuator mode; accepted: " + names(enum_names<model::ActuatorMode>()));
      modes.push_back(*m);
    }
  }
  engine::TransitionOptions base;
  base.trim = trim;
  base.seed = trim.seed;
  const auto integer_option = [&](const char* k, int& field, long long lo) {
    if (!g.contains(k)) return;
    const long long x = integer(g[k], key + "." + k);
    if (x < lo || x > 100000) fail(key + "." + k, std::to_string(x) + ": must be in [" + std::to_string(lo) + ", 100000]");
    field = static_cast<int>(x);
  };
  integer_option("intervals", base.intervals, 1);
  if (g.contains("coarse_intervals")) {
    int c = 0;
    integer_option("coarse_intervals", c, 0);
    base.coarse_intervals = c;
  }
  integer_option("substeps", base.substeps, 1);
  integer_option("max_iterations", base.max_iterations, 1);
  integer_option("starts", base.starts, 1);
  for (auto [k, field, degrees] : {std::tuple{"pitch_min", &base.pitch_min, true}, {"pitch_max", &base.pitch_max, true},
                                   {"hover_pitch_limit", &base.hover_pitch_limit, true},
                                   {"time_limit", &base.time_limit_s, false}, {"tolerance", &base.tolerance, false},
                                   {"target_tolerance", &base.target_tolerance, false},
                                   {"barrier_weight", &base.barrier_weight, false},
                                   {"optimality_tolerance", &base.optimality_tolerance, false}})
    if (g.contains(k)) *field = degrees ? model::deg_to_rad(number(g[k], key + "." + k)) : number(g[k], key + "." + k);
  if (g.contains("solver")) {
    const Json& x = g["solver"];
    const auto m = x.is_string() ? parse_enum<engine::TransitionSolver>(x.get<std::string>()) : std::nullopt;
    if (!m) fail(key + ".solver", x.dump() + ": unknown solver; accepted: " + names(enum_names<engine::TransitionSolver>()));
    base.solver = *m;
  }
  Seeding seeding = Seeding::kSiblingsNeighbours;
  if (g.contains("seeding")) {
    const Json& x = g["seeding"];
    const auto m = x.is_string() ? parse_enum<Seeding>(x.get<std::string>()) : std::nullopt;
    if (!m) fail(key + ".seeding", x.dump() + ": unknown seeding; accepted: " + names(enum_names<Seeding>()));
    seeding = *m;
  }
  for (auto [k, field] : {std::pair{"hard_terminal", &base.hard_terminal}, {"barrier", &base.barrier}})
    if (g.contains(k)) {
      if (!g[k].is_boolean()) fail(key + "." + k, "must be true or false");
      *field = g[k].get<bool>();
    }
  const std::vector<double> finals = g.contains("final_airspeed") ? numbers(g["final_airspeed"], key + ".final_airspeed")
                                                                  : std::vector<double>{base.final_airspeed};
  const std::vector<double> climbs =
      g.contains("climb_speed") ? numbers(g["climb_speed"], key + ".climb_speed") : std::vector<double>{base.climb_speed};
  const std::vector<double> gains = g.contains("altitude_gain") ? numbers(g["altitude_gain"], key + ".altitude_gain")
                                                                : std::vector<double>{base.altitude_gain};
  const bool has_initial = g.contains("initial");
  const std::vector<model::State<double>> given = has_initial ? initial_states(g["initial"], key + ".initial")
                                                              : std::vector<model::State<double>>{};
  double cases = static_cast<double>(out.size()) + static_cast<double>(objectives.size() * modes.size()) *
                                                      static_cast<double>(has_initial ? given.size() : 1) *
                                                      static_cast<double>(finals.size() * climbs.size() * gains.size());
  for (const char* c : {"u0", "w0", "q0", "x0", "z0", "theta0"})
    if (g.contains(c)) cases *= static_cast<double>(as_list(g[c], key + "." + c).size());
  if (cases > kMaxTransitionCases)
    fail(key, "gives more than " + std::to_string(static_cast<long long>(kMaxTransitionCases)) +
                  " transition cases (the product of its lists)");
  const std::size_t first = out.size();
  std::size_t combinations = 0;  // per objective
  for (Objective ob : objectives) {
    const engine::ObjectiveInfo& info = engine::objective_info(ob);
    if (!has_initial && info.initial_required)
      fail(key + ".initial", "missing: " + std::string(info.name) + " needs the initial state from the spec");
    std::vector<model::State<double>> starts = has_initial ? given : std::vector{info.default_initial};
    starts = with_component_axes(g, key, starts);
    // Every combination of the lists, the actuator mode varying slowest.
    const std::array<std::size_t, 5> sizes{modes.size(), starts.size(), finals.size(), climbs.size(), gains.size()};
    combinations = product_size(sizes);
    for (std::size_t i = 0; i < combinations; ++i) {
      const auto element = [&](std::size_t k) { return product_element(sizes, k, i); };
      TransitionCaseSpec c;
      c.options = base;
      c.options.objective = ob;
      c.options.actuator = modes[element(0)];
      c.options.initial = starts[element(1)];
      c.options.final_airspeed = finals[element(2)];
      c.options.climb_speed = climbs[element(3)];
      c.options.altitude_gain = gains[element(4)];
      if (g.contains("weights")) c.options.weights = weights(g["weights"], key + ".weights", ob);
      if (const std::string e = c.options.validate(); !e.empty()) fail(key, e);
      c.target_value = target_value(c.options);
      c.seeding = seeding;
      out.push_back(c);
    }
  }
  link_seed_group(g, has_initial ? given.size() : 1, first, combinations, {finals.size(), climbs.size(), gains.size()},
                  out);
}

}  // namespace

std::vector<TransitionCaseSpec> parse_transitions(const Json& j, const engine::TrimOptions& trim) {
  const Json list = j.is_array() ? j : Json::array({j});
  if (list.empty()) fail("transitions", "empty list: give at least one group");
  std::vector<TransitionCaseSpec> out;
  for (std::size_t i = 0; i < list.size(); ++i)
    parse_group(list[i], "transitions[" + std::to_string(i) + "]", trim, out);
  return out;
}

}  // namespace tailsweep::jobs::internal
