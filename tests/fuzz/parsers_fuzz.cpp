// libFuzzer target: arbitrary bytes through the strict JSON reader, the spec
// parser and the vehicle parser. Each may refuse its input only with
// std::invalid_argument (the message a user sees); anything else (a crash,
// a sanitizer finding, another exception, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/model/json_file.hpp"
#include "tailsweep/model/vehicle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tailsweep;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::ordered_json j;
  try {
    j = model::parse_json_strictly(text, "fuzz input");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  try {
    // A small grid bound keeps each input fast; the checks are the same.
    jobs::parse_spec(j, jobs::SpecOptions{.max_points = 100'000, .base_dir = "/nonexistent"});
  } catch (const std::invalid_argument&) {
  }
  try {
    if (j.is_object()) model::vehicle_from_json(nlohmann::json::parse(j.dump()), model::Vehicle{}, "fuzz input");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
