// Checked reading of spec JSON (private to the jobs layer): every failure
// throws std::invalid_argument "spec: KEY: what is wrong".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tailsweep::jobs::internal {

using Json = nlohmann::ordered_json;

/// Most transition cases of a spec (designs x cases per design).
inline constexpr double kMaxTransitionCases = 1e6;

[[noreturn]] void fail(const std::string& key, const std::string& what);

/// Rejects keys of `j` outside `allowed`, suggesting the nearest one.
void check_keys(const Json& j, const std::string& where, const std::vector<std::string>& allowed);

/// "where.key" (or "key" at the top level).
std::string path(const std::string& where, const std::string& key);

/// A finite number.
double number(const Json& j, const std::string& key);

/// An integer.
long long integer(const Json& j, const std::string& key);

/// Number of values of an axis (a non-empty list, {start, stop, num} or
/// {start, stop, step}, at most 10^8), checked without making them.
std::size_t axis_size(const Json& j, const std::string& key);

/// Axis values (axis_size() checks the axis first); strictly increasing.
std::vector<double> axis_values(const Json& j, const std::string& key);

}  // namespace tailsweep::jobs::internal
