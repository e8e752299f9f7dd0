// The `transitions` part of a spec (private to the jobs layer).
#pragma once

#include <vector>

#include "json_checks.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs::internal {

/// Parses `transitions`: a list of groups, each the product of its lists;
/// every case's target and start trims take `trim` (the spec's).
std::vector<TransitionCaseSpec> parse_transitions(const Json& j, const engine::TrimOptions& trim);

}  // namespace tailsweep::jobs::internal
