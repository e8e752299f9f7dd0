// What built this binary: shown by `tailsweep --version`, stored in every
// file's `source` attribute and in the journal header.
#pragma once

#include <string>

namespace tailsweep::jobs {

/// "tailsweep VERSION (GIT_SHA)".
std::string build_id();

}  // namespace tailsweep::jobs
