// TaskEdges (tailsweep/outputs/internal/task_edges.hpp: TBB's task
// hand-offs told to ThreadSanitizer) in the jobs layer's namespace.
#pragma once

#include "tailsweep/outputs/internal/task_edges.hpp"

namespace tailsweep::jobs::internal {

using outputs::internal::TaskEdges;

}  // namespace tailsweep::jobs::internal
