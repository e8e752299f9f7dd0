// The version of the engine's results: part of every job identity
// (tailsweep/jobs/job_identity.hpp), so that results computed by an engine
// that computes differently are never reused. Bump it in any change that
// alters a result of a trim or transition job for the same inputs (the
// example digests of tests/data/example-digests.json changing is the sign).
#pragma once

#include <cstdint>

namespace tailsweep::engine {

inline constexpr std::uint32_t kResultVersion = 4;

}  // namespace tailsweep::engine
