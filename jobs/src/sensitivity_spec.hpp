// The spec's `sensitivities` switch (private to the jobs layer).
#pragma once

#include <cstddef>
#include <vector>

#include "json_checks.hpp"

namespace tailsweep::jobs::internal {

/// The parameters (indices into model::parameter_table()) whose design
/// sensitivities a run writes, from the spec's top-level `sensitivities`:
/// true (every parameter, in table order), false (none: the default) or a
/// non-empty list of distinct parameter symbols (in the list's order).
std::vector<std::size_t> parse_sensitivities(const Json& j);

}  // namespace tailsweep::jobs::internal
