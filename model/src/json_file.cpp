// Strict JSON reading (tailsweep/model/json_file.hpp): a SAX handler that
// builds the document, refusing duplicate keys and deep nesting as it goes.
#include "tailsweep/model/json_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

namespace tailsweep::model {
namespace {

using Json = nlohmann::ordered_json;

class StrictBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  bool null() { return put(nullptr) != nullptr; }
  bool boolean(bool b) { return put(b) != nullptr; }
  bool number_integer(number_integer_t x) { return put(x) != nullptr; }
  bool number_unsigned(number_unsigned_t x) { return put(x) != nullptr; }
  bool number_float(number_float_t x, const string_t&) { return put(x) != nullptr; }
  bool string(string_t& s) { return put(std::move(s)) != nullptr; }
  bool binary(binary_t& b) { return put(Json::binary(std::move(b))) != nullptr; }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& k) {
    if (open_.back().json->contains(k)) return refuse("duplicate key '" + k + "' (each key may appear once)", k);
    open_.back().key = std::move(k);
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::json::exception& e) {
    position_ = position;
    std::string text = e.what();
    if (const auto colon = text.find(": "); text.rfind("[json.exception.parse_error", 0) == 0 && colon != std::string::npos)
      text = text.substr(colon + 2);  // drop nlohmann's prefix and its own position
    else if (e.id == 406) {
      text = "number '" + token + "' is beyond the range of a double";
      position_ = position - std::min(position, token.size());  // where the number starts
    }
    else if (const auto bracket = text.find("] "); bracket != std::string::npos)
      text = text.substr(bracket + 2);
    return refuse(text, "");
  }

  Json result() { return std::move(root_); }
  const std::string& problem() const { return problem_; }
  /// Byte offset of a parse error; none when the builder refused.
  std::optional<std::size_t> position() const { return position_; }

 private:
  struct Open {
    Json* json;
    std::string key;  // the key being filled, in an object
  };

  Json* put(Json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& parent = *open_.back().json;
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    Json& slot = parent[open_.back().key];
    slot = std::move(value);
    return &slot;
  }
  bool open(Json container) {
    if (open_.size() >= kMaxJsonDepth) {
      problem_ = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels of objects and arrays";
      return false;
    }
    Json* j = put(std::move(container));
    open_.push_back({j, {}});
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }
  bool refuse(const std::string& problem, const std::string& new_key) {
    std::string path;
    for (const Open& o : open_) {
      const bool innermost = &o == &open_.back();
      // An array's open child is its last element; the innermost array's
      // next element is the one being read.
      if (o.json->is_array()) path += "[" + std::to_string(o.json->size() - (innermost ? 0 : 1)) + "]";
      else if (innermost && !new_key.empty()) path += (path.empty() ? "" : ".") + new_key;
      else if (!o.key.empty()) path += (path.empty() ? "" : ".") + o.key;
    }
    problem_ = path.empty() ? problem : "key " + path + ": " + problem;
    return false;
  }

  Json root_;
  std::vector<Open> open_;
  std::string problem_;
  std::optional<std::size_t> position_;
};

/// "line L, column C" of byte offset `offset` (1-based).
std::string line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

nlohmann::ordered_json parse_json_strictly(std::string_view text, const std::string& what) {
  StrictBuilder builder;
  // Stopped by a parse error (which gives its offset) or by the builder
  // (a duplicate key, deep nesting: the key path names the place).
  if (!Json::sax_parse(text, &builder, Json::input_format_t::json, true, false)) {
    const std::string where = builder.position() ? line_column(text, *builder.position()) + ": " : "";
    throw std::invalid_argument(what + ": " + where + builder.problem());
  }
  return builder.result();
}

nlohmann::ordered_json read_json_file(const std::string& path, const std::string& kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + kind + " '" + path + "'");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxJsonBytes)
    throw std::invalid_argument(kind + " '" + path + "': " + std::to_string(size) + " bytes, larger than " +
                                std::to_string(kMaxJsonBytes >> 20) + " MiB; a " + kind + " is a small JSON text");
  std::string text;  // read with the same bound: a pipe or device has no size
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxJsonBytes)
      throw std::invalid_argument(kind + " '" + path + "': larger than " + std::to_string(kMaxJsonBytes >> 20) +
                                  " MiB; a " + kind + " is a small JSON text");
  }
  return parse_json_strictly(text, kind + " '" + path + "'");
}

}  // namespace tailsweep::model
