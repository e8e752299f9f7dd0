// SweepWriter (tailsweep/outputs/sweep_file.hpp): the constructor lays out
// /provenance, /designs, /static and, with transition cases, /transitions
// and /trajectories (docs/hdf5-layout.md); a writer thread owns the file
// while workers submit static trim columns and transition cases (whose
// trajectories it appends in case order); finish() writes the envelopes,
// the /transitions rows, /messages, the provenance and the root attributes
// and closes the file.
#include "tailsweep/outputs/sweep_file.hpp"

#include <tbb/concurrent_queue.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <utility>
#include <variant>

#include "tailsweep/model/units.hpp"
#include "tailsweep/outputs/h5.hpp"
#include "chunk_codec.hpp"

namespace tailsweep::outputs {
namespace {

using engine::TrimPoint;
using engine::TrimStatus;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::string_view kFormatVersion = "1.0";

/// Grid variables are chunked [1, pitch, block] and written a block of
/// airspeed columns at a time, once all its columns have arrived: whole
/// chunks, compressed as they complete, never rewritten. The block is as
/// wide as a 1-byte variable needs for a 10 KiB chunk, and at least as wide
/// as a 64 KiB chunk of doubles.
/// Deflate level of the grid chunks (the fastest; see docs/hdf5-layout.md).
constexpr int kDeflateLevel = 1;

std::size_t block_width(std::size_t n_pitch, std::size_t n_airspeed) {
  const std::size_t for_bytes = (10u * 1024 + n_pitch - 1) / std::max<std::size_t>(n_pitch, 1);
  const std::size_t for_doubles = (64u * 1024) / (8 * std::max<std::size_t>(n_pitch, 1));
  return std::clamp<std::size_t>(std::max(for_bytes, for_doubles), 1, std::max<std::size_t>(n_airspeed, 1));
}

/// CF metadata of a variable.
struct Metadata {
  std::string_view units;      ///< UDUNITS spelling, "1" when dimensionless
  std::string_view long_name;
};

/// A variable with one element per `Row` (a trim point, a transition case,
/// a trajectory sample).
template <class T, class Row>
struct Variable {
  const char* name;
  Metadata metadata;
  std::optional<T> fill;        ///< HDF5 fill and _FillValue of never-written elements;
                                ///< none where 0 is a value (HDF5's default fill, 0)
  T (*value)(const Row&);       ///< the element, in file units
};

/// A [design, pitch, airspeed] variable: one element per trim point.
template <class T>
using GridVariable = Variable<T, TrimPoint>;

constexpr GridVariable<std::uint8_t> kTrimmed{
    "trimmed", {"1", "trim found (1) or not (0)"}, std::nullopt,
    [](const TrimPoint& p) -> std::uint8_t { return p.status == TrimStatus::kTrimmed ? 1 : 0; }};

constexpr GridVariable<std::int8_t> kStatus{
    "status", {"1", "outcome of the trim"}, 0,
    [](const TrimPoint& p) { return static_cast<std::int8_t>(p.status); }};

constexpr std::array<std::int8_t, 5> kStatusFlagValues{
    static_cast<std::int8_t>(TrimStatus::kNotRun), static_cast<std::int8_t>(TrimStatus::kTrimmed),
    static_cast<std::int8_t>(TrimStatus::kNoTrim), static_cast<std::int8_t>(TrimStatus::kUndecided),
    static_cast<std::int8_t>(TrimStatus::kError)};
constexpr std::string_view kStatusFlagMeanings = "not_run trimmed no_trim undecided error";
constexpr std::array<std::uint8_t, 2> kTrimmedFlagValues{0, 1};
constexpr std::string_view kTrimmedFlagMeanings = "not_trimmed trimmed";

/// The floating-point grid variables; angles converted from rad to degree.
constexpr std::array<GridVariable<double>, 6> kFloatGrid{{
    {"alpha_out", {"degree", "free-stream angle of attack"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.alpha_out); }},
    {"alpha_in", {"degree", "angle of attack in the propeller slipstream"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.alpha_in); }},
    {"elevon", {"degree", "elevon deflection"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.elevon); }},
    {"thrust", {"N", "total thrust of both propellers"}, kNaN,
     [](const TrimPoint& p) { return p.thrust; }},
    {"flight_path", {"degree", "flight-path angle gamma = theta + 90 degree - alpha_out"}, kNaN,
     [](const TrimPoint& p) { return model::rad_to_deg(p.flight_path); }},
    {"residual", {"N2", "trim residual J = |R|^2 at the stored point"}, kNaN,
     [](const TrimPoint& p) { return p.residual; }},
}};

constexpr GridVariable<std::int32_t> kIterations{
    "iterations", {"1", "damped-Newton iterations, summed over all starts"}, std::nullopt,
    [](const TrimPoint& p) { return p.iterations; }};

/// One column of the static grid: every pitch at one design and airspeed.
struct Column {
  std::size_t design;
  std::size_t airspeed_index;
  std::vector<TrimPoint> points;
};

/// Whether `name` can name an HDF5 link (and a netCDF variable).
bool is_valid_name(std::string_view name) {
  return !name.empty() && name != "." && name.find('/') == std::string_view::npos;
}

void validate(const DesignTable& designs) {
  if (designs.count < 1 ||
      designs.count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("DesignTable.count = " + std::to_string(designs.count) +
                                ": must be in 1..2^31-1");
  }
  if (designs.units.size() != designs.names.size() || designs.values.size() != designs.names.size()) {
    throw std::invalid_argument("DesignTable: names, units and values must have one entry per parameter");
  }
  for (std::size_t k = 0; k < designs.names.size(); ++k) {
    const std::string& name = designs.names[k];
    if (!is_valid_name(name) || name == "design" || name == "design_id") {
      throw std::invalid_argument("DesignTable.names[" + std::to_string(k) + "] = \"" + name +
                                  "\": must be non-empty, without '/', not design or design_id");
    }
    if (std::count(designs.names.begin(), designs.names.end(), name) != 1) {
      throw std::invalid_argument("DesignTable.names: \"" + name + "\" appears twice");
    }
    if (designs.values[k].size() != designs.count) {
      throw std::invalid_argument("DesignTable.values[" + std::to_string(k) + "] (" + name +
                                  ") has " + std::to_string(designs.values[k].size()) +
                                  " values: must have count = " + std::to_string(designs.count));
    }
  }
}

void validate_axis(std::span<const double> axis, const char* field) {
  if (axis.empty()) throw std::invalid_argument(std::string(field) + " is empty");
  const bool increasing = axis.size() < 2 || axis[1] > axis[0];
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const bool ordered = i == 0 || (increasing ? axis[i] > axis[i - 1] : axis[i] < axis[i - 1]);
    if (!std::isfinite(axis[i]) || !ordered) {
      throw std::invalid_argument(std::string(field) + "[" + std::to_string(i) +
                                  "]: values must be finite and strictly monotonic");
    }
  }
}

/// "1" for the spellings of a dimensionless unit ("" and "-").
std::string_view udunits(std::string_view units) {
  return units.empty() || units == "-" ? std::string_view("1") : units;
}

/// Creates variable `name` in `group` over the dimensions of the coordinate
/// variables `scales` (one per axis, attached as dimension scales) with
/// `units`, `long_name` and, when `fill` is set, that fill value as HDF5 fill
/// value and as `_FillValue` of the variable's type.
template <Numeric T>
Handle create_variable(hid_t group, const std::string& name, std::initializer_list<hid_t> scales,
                       const Metadata& metadata, std::optional<T> fill,
                       const DatasetOptions& options = {}) {
  std::vector<hsize_t> dims;
  for (hid_t scale : scales) dims.push_back(dataset_dims(scale).at(0));
  Handle variable = create_dataset<T>(group, name, dims, fill, options);
  set_attribute(variable.id(), "units", metadata.units);
  set_attribute(variable.id(), "long_name", metadata.long_name);
  if (fill) set_attribute(variable.id(), "_FillValue", *fill);
  unsigned axis = 0;
  for (hid_t scale : scales) attach_dimension_scale(variable.id(), scale, axis++);
  return variable;
}

/// Creates the coordinate variable (dimension scale) `name` holding `values`:
/// no _FillValue, as CF wants of coordinates.
template <Numeric T>
Handle create_coordinate(hid_t group, const std::string& name, std::span<const T> values,
                         const Metadata& metadata, const DatasetOptions& options = {}) {
  const hsize_t size = values.size();
  Handle coordinate = create_dataset<T>(group, name, {&size, 1}, std::nullopt, options);
  write_dataset<T>(coordinate.id(), values);
  set_attribute(coordinate.id(), "units", metadata.units);
  set_attribute(coordinate.id(), "long_name", metadata.long_name);
  set_dimension_scale(coordinate.id(), name);
  return coordinate;
}

/// Sets the CF `flag_values` and `flag_meanings` (space separated) of an
/// enumeration variable.
template <Numeric T>
void set_flags(hid_t variable, std::span<const T> values, std::string_view meanings) {
  set_attribute<T>(variable, "flag_values", values);
  set_attribute(variable, "flag_meanings", meanings);
}

/// Writes `column` as the hyperslab [design, :, airspeed_index] of the grid
/// variable `dataset`.
template <class T>
void write_grid_column(hid_t dataset, const Column& column, const GridVariable<T>& variable) {
  std::vector<T> values(column.points.size());
  std::ranges::transform(column.points, values.begin(), variable.value);
  const std::array<hsize_t, 3> start{column.design, 0, column.airspeed_index};
  const std::array<hsize_t, 3> extent{1, values.size(), 1};
  write_hyperslab<T>(dataset, start, extent, values);
}

/// Columns of one design and airspeed block, gathered until complete;
/// points are [pitch][column in block].
struct Block {
  std::size_t received = 0;
  std::vector<TrimPoint> points;
  std::vector<bool> present;
};

/// Number of [design, pitch, airspeed] variables.
constexpr std::size_t kGridVariables = 3 + kFloatGrid.size();

/// A complete block, every variable's chunk encoded by the filter pipeline.
struct EncodedBlock {
  std::size_t design;
  std::size_t first_column;
  std::array<std::vector<unsigned char>, kGridVariables> chunks;
};

/// The chunk [1, n_pitch, chunk_width] of `variable` for a complete block
/// (the last block of a row may be narrower than its chunk: the rest of the
/// chunk lies outside the dataset and is never read), shuffled and deflated.
template <class T>
std::vector<unsigned char> encode_chunk(const Block& block, std::size_t n_pitch, std::size_t chunk_width,
                                        const GridVariable<T>& variable) {
  const std::size_t width = block.present.size();
  std::vector<T> values(n_pitch * chunk_width, variable.fill.value_or(T{}));
  for (std::size_t p = 0; p < n_pitch; ++p)
    for (std::size_t c = 0; c < width; ++c) values[p * chunk_width + c] = variable.value(block.points[p * width + c]);
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  return internal::shuffle_deflate({bytes, values.size() * sizeof(T)}, sizeof(T), kDeflateLevel);
}

/// 0, 1, ..., n-1 as int32 (index coordinates).
std::vector<std::int32_t> indices(std::size_t n) {
  std::vector<std::int32_t> values(n);
  std::iota(values.begin(), values.end(), 0);
  return values;
}

/// Creates the scalar variable `name` with its units and long name.
template <Numeric T>
void write_scalar_variable(hid_t group, const std::string& name, T value, const Metadata& metadata) {
  Handle variable = write_scalar_dataset<T>(group, name, value);
  set_attribute(variable.id(), "units", metadata.units);
  set_attribute(variable.id(), "long_name", metadata.long_name);
}

/// Creates the scalar string variable `name` (text has no units).
void write_text_variable(hid_t group, const std::string& name, std::string_view text,
                         std::string_view long_name) {
  Handle variable = write_string_dataset(group, name, text);
  set_attribute(variable.id(), "long_name", long_name);
}

// ---------------------------------------------------------------- transitions

using engine::TransitionStatus;

/// Trajectories are appended to /trajectories in whole chunks of this many
/// samples (64 KiB of doubles); the remainder of the last one at finish().
constexpr hsize_t kObsChunk = 8192;

/// Names joined by single spaces (CF flag_meanings).
template <class Range>
std::string joined(const Range& names) {
  std::string text;
  for (const auto& name : names) {
    if (!text.empty()) text += ' ';
    text += name;
  }
  return text;
}

/// 0, 1, ..., n-1 as the flag values of an enumeration of n members.
template <class T>
std::vector<T> flag_values(std::size_t n) {
  std::vector<T> values(n);
  std::iota(values.begin(), values.end(), T{0});
  return values;
}

constexpr std::size_t kActuatorModes = 3;     // model::ActuatorMode ideal lag delay
constexpr std::size_t kTransitionStatuses = 6;  // engine::TransitionStatus not_run .. error

std::string actuator_meanings() {
  std::vector<std::string_view> names;
  for (std::size_t m = 0; m < kActuatorModes; ++m)
    names.push_back(model::to_string(static_cast<model::ActuatorMode>(m)));
  return joined(names);
}

std::string transition_status_meanings() {
  std::vector<std::string_view> names;
  for (std::size_t s = 0; s < kTransitionStatuses; ++s)
    names.emplace_back(engine::to_string(static_cast<TransitionStatus>(s)));
  return joined(names);
}

/// A /transitions variable: one element per case.
template <class T>
using CaseVariable = Variable<T, TransitionCase>;

constexpr CaseVariable<std::int32_t> kCaseDesign{
    "design", {"1", "design index of the case (into /designs)"}, std::nullopt,
    [](const TransitionCase& c) { return static_cast<std::int32_t>(c.design); }};
constexpr CaseVariable<std::int8_t> kCaseObjective{
    "objective", {"1", "objective of the transition"}, std::nullopt,
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.objective); }};
constexpr CaseVariable<std::int8_t> kCaseActuator{
    "actuator_mode", {"1", "actuator model: ideal, first-order lag or pure delay"}, std::nullopt,
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.actuator); }};

/// Initial state and target; angles converted from rad to degree.
constexpr std::array<CaseVariable<double>, 7> kCaseInitial{{
    {"u0", {"m s-1", "initial body-axis velocity u"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kU]; }},
    {"w0", {"m s-1", "initial body-axis velocity w"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kW]; }},
    {"q0", {"degree s-1", "initial pitch rate q"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.initial[model::kQ]); }},
    {"x0", {"m", "initial inertial position x"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kX]; }},
    {"z0", {"m", "initial inertial position z (down)"}, kNaN,
     [](const TransitionCase& c) { return c.initial[model::kZ]; }},
    {"theta0", {"degree", "initial pitch angle theta (0: hover, -90 degree: level flight)"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.initial[model::kTheta]); }},
    {"target",
     {"1",
      "target of the objective: final airspeed in m s-1 (forward_J1, forward_J2, "
      "forward_flight), climb speed w_f in m s-1, < 0 climbs (hover_climb), altitude gain in m "
      "(forward_J3); not used by backward_J1..J3"},
     kNaN, [](const TransitionCase& c) { return c.target_value; }},
}};

/// Summary of the optimised transition; angles converted from rad to degree.
constexpr std::array<CaseVariable<double>, 7> kCaseSummary{{
    {"t_final", {"s", "final time t_f of the transition"}, kNaN,
     [](const TransitionCase& c) { return c.result.final_time; }},
    {"final_error", {"1", "norm of the weighted final-state error, SI"}, kNaN,
     [](const TransitionCase& c) { return c.result.final_error; }},
    {"dh_final", {"m", "altitude change h(t_f) - h(0)"}, kNaN,
     [](const TransitionCase& c) { return c.result.dh_final; }},
    {"dh_max_loss", {"m", "largest altitude loss, max over t of h(0) - h(t)"}, kNaN,
     [](const TransitionCase& c) { return c.result.dh_max_loss; }},
    {"alpha_in_max", {"degree", "largest |alpha_in|, angle of attack in the slipstream"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.alpha_in_max); }},
    {"alpha_out_max", {"degree", "largest |alpha_out|, free-stream angle of attack"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.alpha_out_max); }},
    {"q_max", {"degree s-1", "largest |q|, pitch rate"}, kNaN,
     [](const TransitionCase& c) { return model::rad_to_deg(c.result.q_max); }},
}};

constexpr CaseVariable<std::uint8_t> kCaseFeasible{
    "feasible", {"1", "every bound and path constraint held (1) or not (0)"}, std::nullopt,
    [](const TransitionCase& c) -> std::uint8_t { return c.result.feasible ? 1 : 0; }};
constexpr std::array<std::uint8_t, 2> kFeasibleFlagValues{0, 1};
constexpr std::string_view kFeasibleFlagMeanings = "infeasible feasible";

constexpr CaseVariable<std::uint8_t> kCaseTailFirst{
    "tail_first", {"1", "some sample has axial inflow u_a < 0, where momentum theory does not hold (1)"},
    std::nullopt, [](const TransitionCase& c) -> std::uint8_t { return c.result.tail_first ? 1 : 0; }};
constexpr std::string_view kTailFirstFlagMeanings = "no_tail_first_flow tail_first_flow";

constexpr CaseVariable<std::int8_t> kCaseStatus{
    "status", {"1", "outcome of the transition optimisation"}, 0,
    [](const TransitionCase& c) { return static_cast<std::int8_t>(c.result.status); }};

constexpr std::array<CaseVariable<std::int32_t>, 2> kCaseCounts{{
    {"iterations", {"1", "optimiser iterations (gradient evaluations)"}, std::nullopt,
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.iterations); }},
    {"evaluations", {"1", "simulations of the trajectory"}, std::nullopt,
     [](const TransitionCase& c) { return static_cast<std::int32_t>(c.result.evaluations); }},
}};

constexpr std::array<CaseVariable<double>, 2> kCaseCost{{
    {"wall_s", {"s", "wall-clock time of the case"}, kNaN,
     [](const TransitionCase& c) { return c.result.wall_s; }},
    {"objective_value", {"1", "value of the objective function at the answer"}, kNaN,
     [](const TransitionCase& c) { return c.result.objective_value; }},
}};

/// One sample of a trajectory: element `index` of each of its arrays.
struct Sample {
  const engine::Trajectory& trajectory;
  std::size_t index;
  const model::State<double>& state() const { return trajectory.state[index]; }
};

/// The [obs] variables of /trajectories; angles converted from rad to degree.
constexpr std::array<Variable<double, Sample>, 16> kTrajectoryVariables{{
    {"time", {"s", "time since the start of the transition"}, kNaN,
     [](const Sample& s) { return s.trajectory.time[s.index]; }},
    {"u", {"m s-1", "body-axis velocity u"}, kNaN, [](const Sample& s) { return s.state()[model::kU]; }},
    {"w", {"m s-1", "body-axis velocity w"}, kNaN, [](const Sample& s) { return s.state()[model::kW]; }},
    {"q", {"degree s-1", "pitch rate q"}, kNaN,
     [](const Sample& s) { return model::rad_to_deg(s.state()[model::kQ]); }},
    {"x", {"m", "inertial position x (horizontal)"}, kNaN,
     [](const Sample& s) { return s.state()[model::kX]; }},
    {"z", {"m", "inertial position z (down)"}, kNaN,
     [](const Sample& s) { return s.state()[model::kZ]; }},
    {"h", {"m", "altitude h = -z"}, kNaN, [](const Sample& s) { return -s.state()[model::kZ]; }},
    {"theta", {"degree", "pitch angle theta (0: hover, -90 degree: level flight)"}, kNaN,
     [](const Sample& s) { return model::rad_to_deg(s.state()[model::kTheta]); }},
    {"V", {"m s-1", "airspeed V"}, kNaN, [](const Sample& s) { return s.trajectory.airspeed[s.index]; }},
    {"alpha_in", {"degree", "angle of attack in the propeller slipstream"}, kNaN,
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.alpha_in[s.index]); }},
    {"alpha_out", {"degree", "free-stream angle of attack"}, kNaN,
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.alpha_out[s.index]); }},
    {"thrust_cmd", {"N", "commanded total thrust"}, kNaN,
     [](const Sample& s) { return s.trajectory.thrust_cmd[s.index]; }},
    {"thrust", {"N", "realised (acting) total thrust"}, kNaN,
     [](const Sample& s) { return s.trajectory.thrust[s.index]; }},
    {"thrust_limit", {"N", "largest thrust available at the sample"}, kNaN,
     [](const Sample& s) { return s.trajectory.thrust_limit[s.index]; }},
    {"elevon_cmd", {"degree", "commanded elevon deflection"}, kNaN,
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.elevon_cmd[s.index]); }},
    {"elevon", {"degree", "realised elevon deflection"}, kNaN,
     [](const Sample& s) { return model::rad_to_deg(s.trajectory.elevon[s.index]); }},
}};

/// The trajectory of one case in file units, one array per [obs] variable.
struct EncodedTrajectory {
  std::size_t case_index;
  std::array<std::vector<double>, kTrajectoryVariables.size()> columns;
};

/// Number of samples of `t`; throws std::invalid_argument unless every
/// array of `t` has one element per sample.
std::size_t sample_count(const engine::Trajectory& t, std::size_t case_index) {
  const std::size_t n = t.time.size();
  for (std::size_t size : {t.state.size(), t.thrust_cmd.size(), t.elevon_cmd.size(), t.thrust.size(),
                           t.elevon.size(), t.thrust_limit.size(), t.alpha_in.size(),
                           t.alpha_out.size(), t.airspeed.size()}) {
    if (size != n) {
      throw std::invalid_argument("submit_transition(case " + std::to_string(case_index) +
                                  "): the trajectory's arrays must all have time.size() = " +
                                  std::to_string(n) + " elements, one has " + std::to_string(size));
    }
  }
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("submit_transition(case " + std::to_string(case_index) +
                                "): more than 2^31-1 samples");
  }
  return n;
}

EncodedTrajectory encode_trajectory(std::size_t case_index, const engine::Trajectory& t) {
  EncodedTrajectory encoded{case_index, {}};
  for (std::size_t k = 0; k < kTrajectoryVariables.size(); ++k) {
    std::vector<double>& column = encoded.columns[k];
    column.resize(t.time.size());
    for (std::size_t i = 0; i < column.size(); ++i) column[i] = kTrajectoryVariables[k].value({t, i});
  }
  return encoded;
}

/// Creates the [case] variable of `variable` over the coordinate `cases` and
/// writes it: the value of each recorded row, the fill value (or 0) where a
/// case was never submitted.
template <class T>
Handle write_case_variable(hid_t group, hid_t cases, const CaseVariable<T>& variable,
                           const std::vector<std::optional<TransitionCase>>& rows) {
  std::vector<T> values(rows.size());
  std::ranges::transform(rows, values.begin(), [&](const std::optional<TransitionCase>& row) {
    return row ? variable.value(*row) : variable.fill.value_or(T{});
  });
  Handle dataset = create_variable<T>(group, variable.name, {cases}, variable.metadata, variable.fill);
  write_dataset<T>(dataset.id(), values);
  return dataset;
}

/// Grows the 1-D dataset `dataset` of extent `size` by `values`
/// (H5Dset_extent, then a hyperslab write).
template <Numeric T>
void append(hid_t dataset, hsize_t size, std::span<const T> values) {
  const hsize_t grown = size + values.size();
  call_checked("H5Dset_extent", H5Dset_extent, dataset, &grown);
  const hsize_t extent = values.size();
  write_hyperslab<T>(dataset, {&size, 1}, {&extent, 1}, values);
}

/// Creates the 1-D variable-length UTF-8 string variable `name` (netCDF-4
/// NC_STRING) over the coordinate `scale` and writes `texts` (one per
/// element of the scale) to it. Text has no units.
void write_text_array(hid_t group, const std::string& name, hid_t scale,
                      const std::vector<std::string>& texts, std::string_view long_name) {
  Handle type = make_handle("H5Tcopy(H5T_C_S1)", H5Tcopy, H5T_C_S1);
  call_checked("H5Tset_size(variable)", H5Tset_size, type.id(), H5T_VARIABLE);
  call_checked("H5Tset_cset", H5Tset_cset, type.id(), H5T_CSET_UTF8);
  const hsize_t size = texts.size();
  Handle dataset = create_dataset(group, name, type.id(), {&size, 1}, nullptr);
  set_attribute(dataset.id(), "long_name", long_name);
  attach_dimension_scale(dataset.id(), scale, 0);
  if (texts.empty()) return;
  std::vector<const char*> pointers;
  for (const std::string& text : texts) pointers.push_back(text.c_str());
  call_checked("H5Dwrite " + name, H5Dwrite, dataset.id(), type.id(), H5S_ALL, H5S_ALL,
               H5P_DEFAULT, pointers.data());
}

}  // namespace

struct SweepWriter::Impl {
  Impl(const std::string& path, const DesignTable& designs, const StaticAxes& axes,
       const TransitionAxes& transitions, std::size_t queue_capacity);

  void write_designs(const DesignTable& designs);
  void create_static(const StaticAxes& axes);
  /// Whether the sweep has a static grid (else no /static group).
  bool has_static() const { return n_pitch_ > 0 && n_airspeed_ > 0; }
  template <class T>
  Handle create_grid_variable(const GridVariable<T>& variable, hid_t pitch, hid_t airspeed);

  /// Creates /transitions (filled at finish()) and /trajectories with its
  /// [obs] variables of extent 0.
  void create_transition_groups();

  /// Body of the writer thread: writes blocks and trajectories until the
  /// stop signal.
  void run();
  /// Worker side: files the column into its block; a block made complete
  /// is encoded here, on the worker, and queued for the writer.
  void add_column(Column column);
  /// Writer side: stores the encoded chunks of a block.
  void write_block(const EncodedBlock& block);
  /// Writer side: stages the trajectory if every earlier case has arrived
  /// (with those of later cases waiting for it), else keeps it waiting;
  /// appends the whole chunks staged.
  void receive_trajectory(EncodedTrajectory trajectory);
  /// Moves a trajectory to the end of the staged samples.
  void stage(EncodedTrajectory& trajectory);
  /// Appends the staged samples to /trajectories: whole chunks, or all of
  /// them when `all` (the remainder at the end).
  void append_staged(bool all);
  /// After the writer stopped: appends every waiting trajectory in case
  /// order (cases never submitted keep row_size 0), writes row_size,
  /// row_start, the /transitions rows and /messages.
  void write_transition_groups();
  void write_transitions(const std::vector<std::int32_t>& message_ids);
  /// Creates /messages from the distinct non-empty messages, in order of
  /// first appearance by case index; returns each case's message_id (-1:
  /// none).
  std::vector<std::int32_t> write_messages();

  /// After the writer stopped: writes the columns of blocks that never
  /// completed (an interrupted or partial run), column by column.
  void flush_incomplete_blocks();
  /// Calls fn(k, dataset, GridVariable) for the k-th [design, pitch,
  /// airspeed] variable, k < kGridVariables.
  template <class Fn>
  void for_each_grid_variable(Fn&& fn) {
    fn(0, trimmed_.id(), kTrimmed);
    fn(1, status_.id(), kStatus);
    for (std::size_t i = 0; i < kFloatGrid.size(); ++i) fn(2 + i, float_grid_[i].id(), kFloatGrid[i]);
    fn(2 + kFloatGrid.size(), iterations_.id(), kIterations);
  }

  /// Throws the first error of the writer thread, if any; and logic_error
  /// once finish() has begun.
  void check_accepting(const char* caller);
  void stop_writer() noexcept;
  void write_envelopes();
  void write_provenance(const RunInfo& info);
  void write_root_attributes(const RunInfo& info);
  /// Closes every object but the file.
  void close_objects() noexcept;
  /// Best effort after a failure: marks the file partial and closes it.
  void abandon() noexcept;

  std::size_t n_designs_ = 0;
  std::size_t n_pitch_ = 0;
  std::size_t n_airspeed_ = 0;
  std::size_t block_width_ = 1;
  std::mutex blocks_mutex_;                                        // guards pending_
  std::map<std::pair<std::size_t, std::size_t>, Block> pending_;  // (design, block index)

  Handle file_;
  Handle provenance_;     // created empty so that groups are in layout order
  Handle static_;
  Handle static_design_;  // the design coordinate of /static
  Handle trimmed_;
  Handle status_;
  std::array<Handle, kFloatGrid.size()> float_grid_;
  Handle iterations_;
  Handle v_min_;
  Handle v_max_;
  Handle intervals_;

  std::size_t n_cases_ = 0;
  Handle transitions_;       // /transitions, filled at finish()
  Handle trajectories_;      // /trajectories
  Handle trajectory_case_;   // its case coordinate
  Handle row_size_;
  Handle row_start_;
  Handle obs_;               // the obs coordinate, extended with the variables
  std::array<Handle, kTrajectoryVariables.size()> trajectory_variables_;
  // Writer thread only (and finish() after it stopped):
  std::size_t next_case_ = 0;                          // first case not yet staged
  std::map<std::size_t, EncodedTrajectory> waiting_;   // arrived before an earlier case
  std::array<std::vector<double>, kTrajectoryVariables.size()> staged_;
  hsize_t obs_written_ = 0;

  tbb::concurrent_bounded_queue<std::optional<std::variant<EncodedBlock, EncodedTrajectory>>>
      queue_;  // nullopt: stop
  std::mutex mutex_;  // guards error_, envelopes_, cases_, row_sizes_
  std::exception_ptr error_;
  std::vector<std::optional<engine::Envelope>> envelopes_;
  std::vector<std::optional<TransitionCase>> cases_;  // rows of /transitions, trajectories cleared
  std::vector<std::int32_t> row_sizes_;               // samples of each case's trajectory
  std::atomic<bool> accepting_{true};  // until finish() or the destructor begins
  std::thread writer_;                 // started last: nothing after it may throw
};

SweepWriter::Impl::Impl(const std::string& path, const DesignTable& designs,
                        const StaticAxes& axes, const TransitionAxes& transitions,
                        std::size_t queue_capacity)
    : n_designs_(designs.count),
      n_pitch_(axes.pitch_deg.size()),
      n_airspeed_(axes.airspeed_mps.size()),
      block_width_(block_width(n_pitch_, n_airspeed_)),
      n_cases_(transitions.cases) {
  validate(designs);
  if (has_static()) {
    validate_axis(axes.pitch_deg, "StaticAxes.pitch_deg");
    validate_axis(axes.airspeed_mps, "StaticAxes.airspeed_mps");
  } else if (n_pitch_ + n_airspeed_ > 0) {
    throw std::invalid_argument("StaticAxes: give both pitch_deg and airspeed_mps, or neither");
  }
  if (queue_capacity < 1) throw std::invalid_argument("SweepWriter queue_capacity = 0: must be >= 1");
  if (n_cases_ > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("TransitionAxes.cases = " + std::to_string(n_cases_) +
                                ": must be below 2^31");
  }
  queue_.set_capacity(static_cast<std::ptrdiff_t>(queue_capacity));
  envelopes_.resize(n_designs_);
  cases_.resize(n_cases_);
  row_sizes_.assign(n_cases_, 0);

  file_ = create_file(path);
  provenance_ = create_group(file_.id(), "provenance");
  write_designs(designs);
  if (has_static()) create_static(axes);
  if (n_cases_ > 0) create_transition_groups();
  writer_ = std::thread([this] { run(); });
}

void SweepWriter::Impl::write_designs(const DesignTable& designs) {
  Handle group = create_group(file_.id(), "designs");
  const std::vector<std::int32_t> ids = indices(n_designs_);
  Handle design = create_coordinate<std::int32_t>(group.id(), "design", ids, {"1", "design index"});
  Handle design_id = create_variable<std::int32_t>(
      group.id(), "design_id", {design.id()},
      {"1", "design identifier: index of the design in the sweep"}, std::nullopt);
  write_dataset<std::int32_t>(design_id.id(), ids);
  for (std::size_t k = 0; k < designs.names.size(); ++k) {
    const std::string long_name = "vehicle parameter " + designs.names[k] + " (docs/model.md section 7)";
    Handle parameter = create_variable<double>(group.id(), designs.names[k], {design.id()},
                                               {udunits(designs.units[k]), long_name}, kNaN);
    write_dataset<double>(parameter.id(), designs.values[k]);
  }
}

template <class T>
Handle SweepWriter::Impl::create_grid_variable(const GridVariable<T>& variable, hid_t pitch,
                                               hid_t airspeed) {
  DatasetOptions options;
  options.chunk_dims = {1, std::max<hsize_t>(n_pitch_, 1), block_width_};
  options.deflate_level = kDeflateLevel;
  return create_variable<T>(static_.id(), variable.name, {static_design_.id(), pitch, airspeed},
                            variable.metadata, variable.fill, options);
}

void SweepWriter::Impl::create_static(const StaticAxes& axes) {
  static_ = create_group(file_.id(), "static");
  static_design_ = create_coordinate<std::int32_t>(static_.id(), "design", indices(n_designs_),
                                                   {"1", "design index"});
  Handle pitch = create_coordinate<double>(
      static_.id(), "pitch", axes.pitch_deg,
      {"degree", "pitch angle theta (0: hover, -90 degree: level flight)"});
  Handle airspeed = create_coordinate<double>(static_.id(), "airspeed", axes.airspeed_mps,
                                              {"m s-1", "airspeed V"});

  const auto grid_variable = [&](const auto& variable) {
    return create_grid_variable(variable, pitch.id(), airspeed.id());
  };
  trimmed_ = grid_variable(kTrimmed);
  set_flags<std::uint8_t>(trimmed_.id(), kTrimmedFlagValues, kTrimmedFlagMeanings);
  status_ = grid_variable(kStatus);
  set_flags<std::int8_t>(status_.id(), kStatusFlagValues, kStatusFlagMeanings);
  for (std::size_t i = 0; i < kFloatGrid.size(); ++i) float_grid_[i] = grid_variable(kFloatGrid[i]);
  iterations_ = grid_variable(kIterations);

  v_min_ = create_variable<double>(static_.id(), "v_min", {static_design_.id(), pitch.id()},
                                   {"m s-1", "lowest trimmable airspeed of the pitch row"}, kNaN);
  v_max_ = create_variable<double>(static_.id(), "v_max", {static_design_.id(), pitch.id()},
                                   {"m s-1", "highest trimmable airspeed of the pitch row"}, kNaN);
  // A count: 0 is a value, not missing, so no _FillValue.
  intervals_ = create_variable<std::int32_t>(
      static_.id(), "intervals", {static_design_.id(), pitch.id()},
      {"1", "number of trimmable airspeed intervals of the pitch row"}, std::nullopt);
}

void SweepWriter::Impl::create_transition_groups() {
  transitions_ = create_group(file_.id(), "transitions");
  trajectories_ = create_group(file_.id(), "trajectories");
  const hid_t group = trajectories_.id();
  set_attribute(group, "featureType", "trajectory");
  trajectory_case_ = create_coordinate<std::int32_t>(group, "case", indices(n_cases_),
                                                     {"1", "transition case index"});
  DatasetOptions appended;  // extent 0, unlimited, grown a whole chunk at a time
  appended.chunk_dims = {kObsChunk};
  obs_ = create_coordinate<std::int64_t>(group, "obs", {},
                                         {"1", "index of a trajectory sample"}, appended);
  // CF contiguous ragged array: the samples of case k are the row_size[k]
  // after those of cases 0..k-1.
  row_size_ = create_variable<std::int32_t>(group, "row_size", {trajectory_case_.id()},
                                            {"1", "number of trajectory samples of the case"},
                                            std::nullopt);
  set_attribute(row_size_.id(), "sample_dimension", "obs");
  row_start_ = create_variable<std::int64_t>(
      group, "row_start", {trajectory_case_.id()},
      {"1", "index of the first sample of the case, the sum of the earlier row_size"},
      std::nullopt);
  for (std::size_t k = 0; k < kTrajectoryVariables.size(); ++k) {
    const auto& variable = kTrajectoryVariables[k];
    trajectory_variables_[k] = create_variable<double>(group, variable.name, {obs_.id()},
                                                       variable.metadata, variable.fill, appended);
  }
}

void SweepWriter::Impl::run() {
  std::optional<std::variant<EncodedBlock, EncodedTrajectory>> item;
  for (;;) {
    try {
      queue_.pop(item);
    } catch (const tbb::user_abort&) {
      return;  // stop_writer() could not queue the stop signal
    }
    if (!item) return;
    {
      // After an error keep draining, so that no submitter blocks forever.
      const std::lock_guard lock(mutex_);
      if (error_) continue;
    }
    try {
      if (auto* block = std::get_if<EncodedBlock>(&*item)) {
        write_block(*block);
      } else {
        receive_trajectory(std::get<EncodedTrajectory>(std::move(*item)));
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
  }
}

void SweepWriter::Impl::add_column(Column column) {
  const std::size_t index = column.airspeed_index / block_width_;
  const std::size_t first = index * block_width_;
  const std::size_t width = std::min(block_width_, n_airspeed_ - first);
  Block complete;
  {
    const std::lock_guard lock(blocks_mutex_);
    Block& block = pending_[{column.design, index}];
    if (block.points.empty()) {
      block.points.resize(n_pitch_ * width);
      block.present.assign(width, false);
    }
    const std::size_t c = column.airspeed_index - first;
    for (std::size_t p = 0; p < n_pitch_; ++p) block.points[p * width + c] = column.points[p];
    if (!block.present[c]) ++block.received;
    block.present[c] = true;
    if (block.received < width) return;
    complete = std::move(block);
    pending_.erase({column.design, index});
  }
  EncodedBlock encoded{column.design, first, {}};
  for_each_grid_variable([&](std::size_t k, hid_t, const auto& variable) {
    encoded.chunks[k] = encode_chunk(complete, n_pitch_, block_width_, variable);
  });
  queue_.push(std::move(encoded));
}

void SweepWriter::Impl::write_block(const EncodedBlock& block) {
  const std::array<hsize_t, 3> offset{block.design, 0, block.first_column};
  for_each_grid_variable([&](std::size_t k, hid_t dataset, const auto&) {
    write_chunk(dataset, offset, block.chunks[k]);
  });
}

void SweepWriter::Impl::receive_trajectory(EncodedTrajectory trajectory) {
  if (trajectory.case_index != next_case_) {
    waiting_.emplace(trajectory.case_index, std::move(trajectory));
    return;
  }
  stage(trajectory);
  for (auto next = waiting_.begin(); next != waiting_.end() && next->first == next_case_;
       next = waiting_.erase(next)) {
    stage(next->second);
  }
  append_staged(false);
}

void SweepWriter::Impl::stage(EncodedTrajectory& trajectory) {
  for (std::size_t k = 0; k < staged_.size(); ++k) {
    staged_[k].insert(staged_[k].end(), trajectory.columns[k].begin(), trajectory.columns[k].end());
  }
  next_case_ = trajectory.case_index + 1;
}

void SweepWriter::Impl::append_staged(bool all) {
  const hsize_t staged = staged_[0].size();
  const hsize_t count = all ? staged : staged / kObsChunk * kObsChunk;
  if (count == 0) return;
  std::vector<std::int64_t> obs(count);
  std::iota(obs.begin(), obs.end(), static_cast<std::int64_t>(obs_written_));
  append<std::int64_t>(obs_.id(), obs_written_, obs);
  for (std::size_t k = 0; k < staged_.size(); ++k) {
    std::vector<double>& column = staged_[k];
    append<double>(trajectory_variables_[k].id(), obs_written_, std::span(column).first(count));
    column.erase(column.begin(), column.begin() + static_cast<std::ptrdiff_t>(count));
  }
  obs_written_ += count;
}

void SweepWriter::Impl::write_transition_groups() {
  if (n_cases_ == 0) return;
  // The cases that never arrived have no samples: the waiting ones follow.
  for (auto& [index, trajectory] : waiting_) stage(trajectory);
  waiting_.clear();
  append_staged(true);
  std::vector<std::int64_t> row_start(n_cases_);
  std::exclusive_scan(row_sizes_.begin(), row_sizes_.end(), row_start.begin(), std::int64_t{0});
  write_dataset<std::int32_t>(row_size_.id(), row_sizes_);
  write_dataset<std::int64_t>(row_start_.id(), row_start);
  write_transitions(write_messages());
}

std::vector<std::int32_t> SweepWriter::Impl::write_messages() {
  std::vector<std::int32_t> ids(n_cases_, -1);
  std::vector<std::string> texts;
  std::map<std::string_view, std::int32_t> known;
  for (std::size_t k = 0; k < n_cases_; ++k) {
    if (!cases_[k] || cases_[k]->result.message.empty()) continue;
    const std::string& text = cases_[k]->result.message;
    const auto [it, inserted] = known.try_emplace(text, static_cast<std::int32_t>(texts.size()));
    if (inserted) texts.push_back(text);
    ids[k] = it->second;
  }
  Handle group = create_group(file_.id(), "messages");
  Handle message = create_coordinate<std::int32_t>(group.id(), "message", indices(texts.size()),
                                                   {"1", "message index (/transitions/message_id)"});
  write_text_array(group.id(), "text", message.id(), texts,
                   "text of a distinct message of the transition cases");
  return ids;
}

void SweepWriter::Impl::write_transitions(const std::vector<std::int32_t>& message_ids) {
  const hid_t group = transitions_.id();
  Handle cases = create_coordinate<std::int32_t>(group, "case", indices(n_cases_),
                                                 {"1", "transition case index"});
  const hid_t c = cases.id();
  write_case_variable(group, c, kCaseDesign, cases_);
  Handle objective = write_case_variable(group, c, kCaseObjective, cases_);
  set_flags<std::int8_t>(objective.id(), flag_values<std::int8_t>(engine::kObjectiveNames.size()),
                         joined(engine::kObjectiveNames));
  Handle actuator = write_case_variable(group, c, kCaseActuator, cases_);
  set_flags<std::int8_t>(actuator.id(), flag_values<std::int8_t>(kActuatorModes), actuator_meanings());
  for (const auto& variable : kCaseInitial) write_case_variable(group, c, variable, cases_);
  for (const auto& variable : kCaseSummary) write_case_variable(group, c, variable, cases_);
  Handle feasible = write_case_variable(group, c, kCaseFeasible, cases_);
  set_flags<std::uint8_t>(feasible.id(), kFeasibleFlagValues, kFeasibleFlagMeanings);
  Handle tail_first = write_case_variable(group, c, kCaseTailFirst, cases_);
  set_flags<std::uint8_t>(tail_first.id(), kFeasibleFlagValues, kTailFirstFlagMeanings);
  Handle status = write_case_variable(group, c, kCaseStatus, cases_);
  set_flags<std::int8_t>(status.id(), flag_values<std::int8_t>(kTransitionStatuses),
                         transition_status_meanings());
  // -1 (no message) is written for every case without one; no _FillValue.
  Handle message_id = create_variable<std::int32_t>(
      group, "message_id", {c}, {"1", "index of the case's message in /messages/text, -1: none"},
      std::nullopt);
  write_dataset<std::int32_t>(message_id.id(), message_ids);
  for (const auto& variable : kCaseCounts) write_case_variable(group, c, variable, cases_);
  for (const auto& variable : kCaseCost) write_case_variable(group, c, variable, cases_);

  // Piecewise-constant commands [case, interval], NaN beyond a case's intervals.
  std::size_t n_intervals = 0;
  for (const auto& row : cases_) {
    if (row) n_intervals = std::max({n_intervals, row->result.commands.elevon.size(),
                                     row->result.commands.thrust.size()});
  }
  Handle interval = create_coordinate<std::int32_t>(group, "interval", indices(n_intervals),
                                                    {"1", "command interval index"});
  const auto write_commands = [&](const char* name, const Metadata& metadata, auto command) {
    std::vector<double> values(n_cases_ * n_intervals, kNaN);
    for (std::size_t k = 0; k < n_cases_; ++k) {
      if (!cases_[k]) continue;
      const std::vector<double>& steps = command(cases_[k]->result.commands);
      for (std::size_t i = 0; i < steps.size(); ++i) values[k * n_intervals + i] = steps[i];
    }
    Handle variable = create_variable<double>(group, name, {c, interval.id()}, metadata, kNaN);
    write_dataset<double>(variable.id(), values);
  };
  write_commands("elevon_cmd_k", {"degree", "elevon command of each interval"},
                 [](const engine::Commands& commands) {
                   std::vector<double> degrees(commands.elevon.size());
                   std::ranges::transform(commands.elevon, degrees.begin(), model::rad_to_deg);
                   return degrees;
                 });
  write_commands("thrust_cmd_k", {"N", "total thrust command of each interval"},
                 [](const engine::Commands& commands) { return commands.thrust; });
}

void SweepWriter::Impl::flush_incomplete_blocks() {
  for (const auto& [key, block] : pending_) {
    const std::size_t width = block.present.size();
    for (std::size_t c = 0; c < width; ++c) {
      if (!block.present[c]) continue;
      Column column{key.first, key.second * block_width_ + c, std::vector<TrimPoint>(n_pitch_)};
      for (std::size_t p = 0; p < n_pitch_; ++p) column.points[p] = block.points[p * width + c];
      for_each_grid_variable([&](std::size_t, hid_t dataset, const auto& variable) {
        write_grid_column(dataset, column, variable);
      });
    }
  }
  pending_.clear();
}

void SweepWriter::Impl::check_accepting(const char* caller) {
  if (!accepting_) throw std::logic_error(std::string(caller) + " after finish()");
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void SweepWriter::Impl::stop_writer() noexcept {
  try {
    queue_.push(std::nullopt);
  } catch (...) {
    queue_.abort();  // out of memory: wake the writer, which then ends by exception
  }
  if (writer_.joinable()) writer_.join();
}

void SweepWriter::Impl::write_envelopes() {
  // Envelopes come from engine::extract_envelope over the StaticAxes grid, so
  // their pitch is already in degree (the grid's unit): no conversion here.
  std::vector<std::int32_t> row_size(n_designs_, 0);
  std::vector<double> boundary_pitch;
  std::vector<double> boundary_airspeed;
  for (std::size_t d = 0; d < n_designs_; ++d) {
    if (!envelopes_[d]) continue;  // v_min, v_max stay NaN, intervals 0
    const engine::Envelope& envelope = *envelopes_[d];
    const std::array<hsize_t, 2> start{d, 0};
    const std::array<hsize_t, 2> extent{1, n_pitch_};
    write_hyperslab<double>(v_min_.id(), start, extent, envelope.v_min);
    write_hyperslab<double>(v_max_.id(), start, extent, envelope.v_max);
    write_hyperslab<std::int32_t>(intervals_.id(), start, extent, envelope.intervals);
    row_size[d] = static_cast<std::int32_t>(envelope.boundary_pitch.size());
    boundary_pitch.insert(boundary_pitch.end(), envelope.boundary_pitch.begin(),
                          envelope.boundary_pitch.end());
    boundary_airspeed.insert(boundary_airspeed.end(), envelope.boundary_airspeed.begin(),
                             envelope.boundary_airspeed.end());
  }

  // CF contiguous ragged array: the boundary of design d is the row_size[d]
  // points after those of designs 0..d-1.
  Handle rows = create_variable<std::int32_t>(static_.id(), "boundary_row_size",
                                              {static_design_.id()},
                                              {"1", "number of boundary points of the design"},
                                              std::nullopt);
  set_attribute(rows.id(), "sample_dimension", "boundary_point");
  write_dataset<std::int32_t>(rows.id(), row_size);
  Handle point = create_coordinate<std::int32_t>(static_.id(), "boundary_point",
                                                 indices(boundary_pitch.size()),
                                                 {"1", "index of a boundary point"});
  Handle pitch = create_variable<double>(
      static_.id(), "boundary_pitch", {point.id()},
      {"degree", "pitch of the envelope boundary, a closed polyline per design"}, kNaN);
  write_dataset<double>(pitch.id(), boundary_pitch);
  Handle airspeed = create_variable<double>(
      static_.id(), "boundary_airspeed", {point.id()},
      {"m s-1", "airspeed of the envelope boundary, a closed polyline per design"}, kNaN);
  write_dataset<double>(airspeed.id(), boundary_airspeed);
}

void SweepWriter::Impl::write_provenance(const RunInfo& info) {
  const hid_t group = provenance_.id();
  write_text_variable(group, "spec_json", info.spec_json, "sweep specification as run (JSON)");
  write_text_variable(group, "vehicle_json", info.vehicle_json,
                      "base vehicle, keys of docs/model.md section 7 (JSON)");
  write_text_variable(group, "build", info.build, "compiler and flags of the build");
  write_text_variable(group, "host", info.host, "host that ran the sweep");
  // Counts and times are scalar variables rather than attributes, so that
  // xarray shows them with their units next to the texts.
  write_scalar_variable<std::int32_t>(group, "threads", info.threads, {"1", "worker threads"});
  write_scalar_variable<std::int32_t>(group, "ranks", info.ranks, {"1", "MPI ranks"});
  write_text_variable(group, "started", info.started, "start of the run, ISO 8601 UTC");
  write_text_variable(group, "finished", info.finished, "end of the run, ISO 8601 UTC");
  write_scalar_variable<double>(group, "wall_s", info.wall_s, {"s", "wall-clock time of the run"});
  for (const auto& [status, count] : info.job_counts) {
    const std::string long_name = "number of jobs that ended with status " + status;
    write_scalar_variable<std::int64_t>(group, "jobs_" + status, count, {"1", long_name});
  }
}

void SweepWriter::Impl::write_root_attributes(const RunInfo& info) {
  const hid_t root = file_.id();
  set_attribute(root, "Conventions", "CF-1.8");
  set_attribute(root, "title", info.title);
  set_attribute(root, "source", info.source);
  set_attribute(root, "format_version", kFormatVersion);
  set_attribute(root, "created", info.started);
  set_attribute<std::uint64_t>(root, "seed", info.seed);
  set_attribute(root, "run_status", info.complete ? "complete" : "partial");
}

void SweepWriter::Impl::close_objects() noexcept {
  for (Handle& handle : trajectory_variables_) handle = Handle();
  for (Handle* handle : {&obs_, &row_start_, &row_size_, &trajectory_case_, &trajectories_,
                         &transitions_}) {
    *handle = Handle();
  }
  for (Handle* handle : {&intervals_, &v_max_, &v_min_, &iterations_, &status_, &trimmed_,
                         &static_design_, &static_, &provenance_}) {
    *handle = Handle();
  }
  for (Handle& handle : float_grid_) handle = Handle();
}

void SweepWriter::Impl::abandon() noexcept {
  try {
    if (!error_) {  // keep what finished
      flush_incomplete_blocks();
      write_transition_groups();
    }
  } catch (...) {
    // Best effort: the file is marked partial below either way.
  }
  close_objects();
  if (!file_) return;
  try {
    set_attribute(file_.id(), "run_status", "partial");
  } catch (...) {
    // The file may be unusable; closing it below is all that is left to do.
  }
  file_ = Handle();
}

SweepWriter::SweepWriter(const std::string& path, const DesignTable& designs,
                         const StaticAxes& axes, std::size_t queue_capacity)
    : SweepWriter(path, designs, axes, TransitionAxes{}, queue_capacity) {}

SweepWriter::SweepWriter(const std::string& path, const DesignTable& designs,
                         const StaticAxes& axes, const TransitionAxes& transitions,
                         std::size_t queue_capacity)
    : impl_(std::make_unique<Impl>(path, designs, axes, transitions, queue_capacity)) {}

SweepWriter::~SweepWriter() {
  if (!impl_->accepting_.exchange(false)) return;  // finish() ran
  impl_->stop_writer();
  impl_->abandon();
}

void SweepWriter::submit_static_column(std::size_t design, std::size_t airspeed_index,
                                       std::vector<engine::TrimPoint> column) {
  if (design >= impl_->n_designs_ || airspeed_index >= impl_->n_airspeed_ ||
      column.size() != impl_->n_pitch_) {
    throw std::invalid_argument("submit_static_column(design " + std::to_string(design) +
                                ", airspeed_index " + std::to_string(airspeed_index) + ", " +
                                std::to_string(column.size()) + " points): the grid has " +
                                std::to_string(impl_->n_designs_) + " designs, " +
                                std::to_string(impl_->n_airspeed_) + " airspeeds, " +
                                std::to_string(impl_->n_pitch_) + " pitches");
  }
  impl_->check_accepting("submit_static_column");
  impl_->add_column(Column{design, airspeed_index, std::move(column)});
}

void SweepWriter::submit_envelope(std::size_t design, engine::Envelope envelope) {
  const std::size_t n_pitch = impl_->n_pitch_;
  if (design >= impl_->n_designs_ || envelope.v_min.size() != n_pitch ||
      envelope.v_max.size() != n_pitch || envelope.intervals.size() != n_pitch ||
      envelope.boundary_pitch.size() != envelope.boundary_airspeed.size()) {
    throw std::invalid_argument("submit_envelope(design " + std::to_string(design) +
                                "): needs design < " + std::to_string(impl_->n_designs_) +
                                ", v_min, v_max, intervals of " + std::to_string(n_pitch) +
                                " rows and boundary_pitch, boundary_airspeed of equal length");
  }
  impl_->check_accepting("submit_envelope");
  const std::lock_guard lock(impl_->mutex_);
  if (impl_->envelopes_[design]) {
    throw std::invalid_argument("submit_envelope: design " + std::to_string(design) +
                                " was already submitted");
  }
  impl_->envelopes_[design] = std::move(envelope);
}

void SweepWriter::submit_transition(std::size_t case_index, const TransitionCase& c) {
  if (case_index >= impl_->n_cases_ || c.design >= impl_->n_designs_) {
    throw std::invalid_argument("submit_transition(case " + std::to_string(case_index) +
                                ", design " + std::to_string(c.design) + "): the file has " +
                                std::to_string(impl_->n_cases_) + " cases, " +
                                std::to_string(impl_->n_designs_) + " designs");
  }
  const std::size_t samples = sample_count(c.result.trajectory, case_index);
  impl_->check_accepting("submit_transition");
  EncodedTrajectory encoded = encode_trajectory(case_index, c.result.trajectory);
  TransitionCase row = c;
  row.result.trajectory = {};  // its samples travel to the writer thread
  {
    const std::lock_guard lock(impl_->mutex_);
    if (impl_->cases_[case_index]) {
      throw std::invalid_argument("submit_transition: case " + std::to_string(case_index) +
                                  " was already submitted");
    }
    impl_->cases_[case_index] = std::move(row);
    impl_->row_sizes_[case_index] = static_cast<std::int32_t>(samples);
  }
  impl_->queue_.push(std::move(encoded));
}

void SweepWriter::finish(const RunInfo& info) {
  for (const auto& [status, count] : info.job_counts) {
    if (!is_valid_name(status)) {
      throw std::invalid_argument("RunInfo.job_counts: status \"" + status +
                                  "\" must be non-empty and without '/'");
    }
  }
  if (!impl_->accepting_.exchange(false)) throw std::logic_error("SweepWriter::finish called twice");
  impl_->stop_writer();
  try {
    if (impl_->error_) std::rethrow_exception(impl_->error_);
    impl_->flush_incomplete_blocks();
    if (impl_->has_static()) impl_->write_envelopes();
    impl_->write_transition_groups();
    impl_->write_provenance(info);
    impl_->write_root_attributes(info);
    impl_->close_objects();
    impl_->file_.close();
  } catch (...) {
    impl_->abandon();
    throw;
  }
}

}  // namespace tailsweep::outputs
