// /transitions and /messages (transition_groups.hpp), written from the
// tables of transition_records.hpp: message deduplication, command arrays.
#include "transition_groups.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "tailsweep/model/units.hpp"
#include "transition_records.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

namespace r = transition_records;

/// Creates /messages under `file` from the distinct non-empty messages, in
/// order of first appearance by case index; returns each case's message_id
/// (-1: none).
std::vector<std::int32_t> write_messages(hid_t file,
                                         const std::vector<std::optional<TransitionCase>>& cases) {
  std::vector<std::int32_t> ids(cases.size(), -1);
  std::vector<std::string> texts;
  std::map<std::string_view, std::int32_t> known;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (!cases[k] || cases[k]->result.message.empty()) continue;
    const std::string& text = cases[k]->result.message;
    const auto [it, inserted] = known.try_emplace(text, static_cast<std::int32_t>(texts.size()));
    if (inserted) texts.push_back(text);
    ids[k] = it->second;
  }
  Handle group = create_group(file, "messages");
  Handle message = create_coordinate<std::int32_t>(group.id(), r::kMessage, indices(texts.size()));
  create_text_variable(group.id(), r::kText, texts, message.id());
  return ids;
}

}  // namespace

void write_transition_rows(hid_t file, hid_t group,
                           const std::vector<std::optional<TransitionCase>>& rows,
                           std::span<const std::string> job_ids) {
  const std::vector<std::int32_t> message_ids = write_messages(file, rows);
  const std::size_t n_cases = rows.size();
  Handle cases = create_coordinate<std::int32_t>(group, r::kCase, indices(n_cases));
  const hid_t c = cases.id();
  write_row_variable(group, c, r::kDesign, rows);
  write_row_variable(group, c, r::kObjective, rows);
  write_row_variable(group, c, r::kActuator, rows);
  for (const auto& variable : r::kInitial) write_row_variable(group, c, variable, rows);
  for (const auto& variable : r::kTarget) write_row_variable(group, c, variable, rows);
  for (const auto& variable : r::kSummary) write_row_variable(group, c, variable, rows);
  write_row_variable(group, c, r::kFeasible, rows);
  write_row_variable(group, c, r::kTailFirst, rows);
  write_row_variable(group, c, r::kStatus, rows);
  Handle message_id = create_variable<std::int32_t>(group, r::kMessageId, {c});
  write_dataset<std::int32_t>(message_id.id(), message_ids);
  for (const auto& variable : r::kCounts) write_row_variable(group, c, variable, rows);
  write_row_variable(group, c, r::kBestStart, rows);
  for (const auto& variable : r::kCost) write_row_variable(group, c, variable, rows);

  std::size_t n_intervals = 0;
  for (const auto& row : rows) {
    if (row) n_intervals = std::max({n_intervals, row->result.commands.elevon.size(),
                                     row->result.commands.thrust.size()});
  }
  Handle interval = create_coordinate<std::int32_t>(group, r::kInterval, indices(n_intervals));
  const auto write_commands = [&](const Field<double>& field, auto command) {
    std::vector<double> values(n_cases * n_intervals, kNaN);
    for (std::size_t k = 0; k < n_cases; ++k) {
      if (!rows[k]) continue;
      const std::vector<double>& steps = command(rows[k]->result.commands);
      for (std::size_t i = 0; i < steps.size(); ++i) values[k * n_intervals + i] = steps[i];
    }
    Handle variable = create_variable<double>(group, field, {c, interval.id()});
    write_dataset<double>(variable.id(), values);
  };
  write_commands(r::kElevonCommands, [](const engine::Commands& commands) {
    std::vector<double> degrees(commands.elevon.size());
    std::ranges::transform(commands.elevon, degrees.begin(), model::rad_to_deg);
    return degrees;
  });
  write_commands(r::kThrustCommands, [](const engine::Commands& commands) { return commands.thrust; });
  create_text_variable(group, r::kJobId, job_ids, c);
}

}  // namespace tailsweep::outputs::internal
