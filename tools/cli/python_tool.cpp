#include "python_tool.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace tailsweep::cli {

std::string self_path() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("tailsweep") : p.string();
}

std::string tools_dir() {
  if (const char* env = std::getenv("TAILSWEEP_TOOLS_DIR"); env && *env) return env;
  const auto installed = std::filesystem::path(self_path()).parent_path().parent_path() / "share/tailsweep/tools";
  if (std::filesystem::exists(installed / "tailsweep_io.py")) return installed.string();
  return TAILSWEEP_SOURCE_TOOLS_DIR;
}

int exec_python_tool(const std::string& script, const std::vector<std::string>& args) {
  const std::string path = tools_dir() + "/" + script;
  if (!std::filesystem::exists(path)) {
    std::cerr << "tailsweep: error: " << path << " not found (set TAILSWEEP_TOOLS_DIR to the tools directory)\n";
    return 2;
  }
  std::vector<std::string> words{TAILSWEEP_PYTHON, path};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  ::execv(TAILSWEEP_PYTHON, argv.data());
  std::cerr << "tailsweep: error: cannot run " << TAILSWEEP_PYTHON << ": " << std::strerror(errno) << "\n";
  return 2;
}

}  // namespace tailsweep::cli
