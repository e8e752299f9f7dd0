// The `transitions` part of a spec (private to the jobs layer).
#pragma once

#include <cstdint>
#include <vector>

#include "json_checks.hpp"
#include "tailsweep/jobs/spec.hpp"

namespace tailsweep::jobs::internal {

/// Parses `transitions`: a list of groups, each the product of its lists;
/// `seed` (the spec seed) seeds the random starts of every case.
std::vector<TransitionCaseSpec> parse_transitions(const Json& j, std::uint64_t seed);

}  // namespace tailsweep::jobs::internal
