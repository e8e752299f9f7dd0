// Sweep specification: the JSON file a user writes, checked completely
// before any work starts. Values in the file are in file units (degrees for
// angles, m/s for speeds); inside, every angle is in radians.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tailsweep/engine/transition.hpp"
#include "tailsweep/engine/trim.hpp"
#include "tailsweep/jobs/designs.hpp"
#include "tailsweep/model/enum_names.hpp"
#include "tailsweep/model/vehicle.hpp"

namespace tailsweep::jobs {

/// Which answers of its seed group re-solve a case from (a transition
/// group's `seeding`; docs/model.md section 6).
enum class Seeding : std::uint8_t {
  kNone = 0,                ///< its own starts only; every case its own seed group
  kSiblings = 1,            ///< the other objectives' answers of the same initial state
  kNeighbours = 2,          ///< the answers of the neighbouring initial states, same objective
  kSiblingsNeighbours = 3,  ///< both (default)
};

}  // namespace tailsweep::jobs

template <>
struct tailsweep::EnumNames<tailsweep::jobs::Seeding> {
  static constexpr std::array<std::string_view, 4> names{"none", "siblings", "neighbours", "siblings+neighbours"};
};

namespace tailsweep::jobs {

/// One transition case of every design: its options (angles in rad), the
/// objective's target value in file units (m/s or m; NaN for backward) and
/// its seed group: the cases of the spec that one job per design solves
/// together, each seeding the others (docs/model.md section 6).
struct TransitionCaseSpec {
  engine::TransitionOptions options;
  double target_value = 0;
  Seeding seeding = Seeding::kSiblingsNeighbours;
  std::size_t seed_group = 0;           ///< its seed group, numbered in spec order
  std::vector<std::size_t> siblings;    ///< spec cases of its group whose answers seed it: other objectives
  std::vector<std::size_t> neighbours;  ///< ... and the neighbouring initial states, same objective
};

/// A checked sweep spec.
struct Spec {
  std::string title;
  std::uint64_t seed = 1;
  model::Vehicle base_vehicle;          ///< file + inline overrides
  std::vector<double> airspeed_mps;     ///< static grid, strictly increasing (empty: none)
  std::vector<double> pitch_rad;        ///< static grid, strictly increasing (empty: none)
  DesignTable designs;                  ///< from the spec's design generator
  engine::TrimOptions trim;
  /// The corridor alone: the static jobs classify the grid's points to find
  /// each pitch row's intervals, whose ends are then solved exactly; the
  /// file holds /static's envelope variables and no [design, pitch,
  /// airspeed] variables.
  bool boundary_only = false;
  std::vector<TransitionCaseSpec> transitions;  ///< cases run for every design
  /// Parameters (indices into model::parameter_table()) whose design
  /// sensitivities are written, in the spec's order; empty: none (default).
  std::vector<std::size_t> sensitivity_parameters;
  /// Also the derivatives of alpha_out, elevon and thrust at every trimmed
  /// grid point (`sensitivities.grid`).
  bool sensitivity_grid = false;
  nlohmann::ordered_json source;        ///< the spec as written (provenance)

  std::size_t design_count() const { return designs.count; }
  std::size_t point_count() const;      ///< designs x pitch x airspeed
  bool has_static() const { return !airspeed_mps.empty(); }
  /// Transition cases of the whole sweep: designs x transitions; case
  /// design * transitions.size() + k is case k of that design.
  std::size_t transition_count() const { return design_count() * transitions.size(); }
  /// Vehicle of design `d` (0-based, in the generator's order).
  model::Vehicle design_vehicle(std::size_t d) const;
  /// Value (file units) of swept parameter `k` at design `d`.
  double design_value(std::size_t k, std::size_t d) const { return designs.values[k][d]; }
};

/// Options of spec checking.
struct SpecOptions {
  bool allow_large = false;                   ///< allow more than max_points
  std::size_t max_points = 100'000'000;       ///< grid size refused without allow_large
  std::filesystem::path base_dir = ".";       ///< relative vehicle files resolve here
};

/// Parses and checks a spec. Throws std::invalid_argument naming the key
/// (as a JSON path, e.g. "axes.pitch.num") and what would be accepted.
Spec parse_spec(const nlohmann::ordered_json& j, const SpecOptions& options = {});

/// Reads a spec file (JSON) and parses it with base_dir = the file's folder.
Spec load_spec(const std::filesystem::path& path, SpecOptions options = {});

}  // namespace tailsweep::jobs
