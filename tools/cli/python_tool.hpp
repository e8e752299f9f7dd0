// The analysis commands (figures, report, export) are Python programs under
// tools/; the CLI runs them with Debian's interpreter in place of itself.
#pragma once

#include <string>
#include <vector>

namespace tailsweep::cli {

/// The directory of the Python tools: $TAILSWEEP_TOOLS_DIR if set, else
/// `<prefix>/share/tailsweep/tools` beside an installed binary, else the
/// source tree's tools/.
std::string tools_dir();

/// This executable's path (for tools that call back into it).
std::string self_path();

/// Replaces this process by `python3 tools_dir()/script args...`; returns only
/// on failure, after printing why (then the exit status to use).
int exec_python_tool(const std::string& script, const std::vector<std::string>& args);

}  // namespace tailsweep::cli
