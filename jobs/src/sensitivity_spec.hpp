// The spec's `sensitivities` switch (private to the jobs layer).
#pragma once

#include <cstddef>
#include <vector>

#include "json_checks.hpp"

namespace tailsweep::jobs::internal {

/// The spec's top-level `sensitivities`.
struct SensitivitySwitch {
  /// The parameters (indices into model::parameter_table()) whose design
  /// sensitivities a run writes.
  std::vector<std::size_t> parameters;
  bool grid = false;  ///< also the derivatives of every trimmed grid point
};

/// `sensitivities`: true (every parameter, in table order), false (none: the
/// default), a non-empty list of distinct parameter symbols (in the list's
/// order), or {"parameters": one of those, "grid": true or false}.
SensitivitySwitch parse_sensitivities(const Json& j);

}  // namespace tailsweep::jobs::internal
