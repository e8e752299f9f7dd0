// The `paper` trim method (private to the engine).
#pragma once

#include <cstdint>

#include "tailsweep/engine/trim.hpp"

namespace tailsweep::engine::internal {

/// See trim_point; method `paper`.
TrimPoint trim_point_paper(const model::Vehicle& v, double airspeed, double pitch,
                           const TrimOptions& o, std::uint64_t point_index);

}  // namespace tailsweep::engine::internal
