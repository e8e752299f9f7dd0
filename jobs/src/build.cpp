// build_id() (tailsweep/jobs/build.hpp) from the generated build_info.hpp.
#include "tailsweep/jobs/build.hpp"

#include "build_info.hpp"

namespace tailsweep::jobs {

std::string build_id() { return std::string("tailsweep ") + build::kVersion + " (" + build::kGitSha + ")"; }

}  // namespace tailsweep::jobs
