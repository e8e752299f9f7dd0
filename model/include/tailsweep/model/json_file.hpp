// Strict reading of the JSON files a user writes (specs, vehicle files):
// nesting depth, size and duplicate keys checked while parsing, every
// error with the file, line, column and key path.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace tailsweep::model {

/// Deepest nesting of objects and arrays accepted.
inline constexpr std::size_t kMaxJsonDepth = 64;
/// Largest JSON file accepted, bytes.
inline constexpr std::size_t kMaxJsonBytes = 64u << 20;

/// Parses `text`. `what` names it in messages ("spec 'a.json'"). Throws
/// std::invalid_argument "WHAT: line L, column C[, key K]: PROBLEM" for a
/// syntax error, a number beyond a double (1e309), a duplicate key (named)
/// or nesting deeper than kMaxJsonDepth.
nlohmann::ordered_json parse_json_strictly(std::string_view text, const std::string& what);

/// Reads the file `path` (at most kMaxJsonBytes) and parses it strictly;
/// `kind` ("spec", "vehicle file") starts every message. Throws
/// std::runtime_error if it cannot be opened, std::invalid_argument for
/// what it holds.
nlohmann::ordered_json read_json_file(const std::string& path, const std::string& kind);

}  // namespace tailsweep::model
