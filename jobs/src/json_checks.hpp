// Checked reading of spec JSON (private to the jobs layer): every failure
// throws std::invalid_argument "spec: KEY: what is wrong".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tailsweep::jobs::internal {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& key, const std::string& what);

/// Rejects keys of `j` outside `allowed`, suggesting the nearest one.
void check_keys(const Json& j, const std::string& where, const std::vector<std::string>& allowed);

/// "where.key" (or "key" at the top level).
std::string path(const std::string& where, const std::string& key);

/// A finite number.
double number(const Json& j, const std::string& key);

/// An integer.
long long integer(const Json& j, const std::string& key);

/// Axis values: a non-empty list, {start, stop, num} or {start, stop,
/// step}; strictly increasing, at most 10^8 of them.
std::vector<double> axis_values(const Json& j, const std::string& key);

}  // namespace tailsweep::jobs::internal
