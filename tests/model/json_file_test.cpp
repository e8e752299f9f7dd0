// Strict JSON reading: duplicate keys, nesting depth, overflowing numbers
// and syntax errors refused with the place named.
#include "tailsweep/model/json_file.hpp"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

namespace tailsweep::model {
namespace {

std::string refusal(const std::string& text) {
  try {
    parse_json_strictly(text, "spec 's.json'");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(JsonFile, ParsesNestedDocumentsInOrder) {
  const auto j = parse_json_strictly(R"({"b": [1, {"c": null}], "a": 2.5})", "t");
  EXPECT_EQ(j.dump(), R"({"b":[1,{"c":null}],"a":2.5})");
}

TEST(JsonFile, RefusesDuplicateKeysByName) {
  EXPECT_EQ(refusal(R"({"vehicle": {"m": -1, "m": 0.8}})"),
            "spec 's.json': key vehicle.m: duplicate key 'm' (each key may appear once)");
  EXPECT_EQ(refusal(R"({"m": 1, "x": [{"k": 1}, {"k": 2, "k": 3}]})"),
            "spec 's.json': key x[1].k: duplicate key 'k' (each key may appear once)");
}

TEST(JsonFile, RefusesDeepNestingWithoutRecursing) {
  const std::size_t deep = 100'000;  // a stack-overflowing depth for a recursive reader
  EXPECT_EQ(refusal(std::string(deep, '[') + std::string(deep, ']')),
            "spec 's.json': nested deeper than 64 levels of objects and arrays");
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_EQ(refusal(ok), "(accepted)");
  const std::string one_more = "[" + ok + "]";
  EXPECT_NE(refusal(one_more).find("nested deeper"), std::string::npos);
}

TEST(JsonFile, NamesLineColumnAndKeyOfAnOverflowingNumber) {
  EXPECT_EQ(refusal("{\"axes\": {\"airspeed\": [0,\n  1e309]}}"),
            "spec 's.json': line 2, column 3: key axes.airspeed[1]: number '1e309' is beyond the range of a double");
}

TEST(JsonFile, NamesLineAndColumnOfASyntaxError) {
  const std::string m = refusal("{\"a\": 1,\n \"b\": tru}");
  EXPECT_EQ(m.rfind("spec 's.json': line 2, column ", 0), 0u) << m;
  EXPECT_NE(m.find("key b: syntax error"), std::string::npos) << m;
}

TEST(JsonFile, ReadsAFileAndRefusesAMissingOrHugeOne) {
  EXPECT_THROW(read_json_file("/nonexistent/x.json", "spec"), std::runtime_error);
  const auto path = std::filesystem::temp_directory_path() / ("tailsweep_json_file_test_" + std::to_string(::getpid()));
  std::ofstream(path).close();
  std::filesystem::resize_file(path, kMaxJsonBytes + 1);  // sparse: refused by its size, never read
  try {
    read_json_file(path.string(), "spec");
    ADD_FAILURE() << "accepted a file above the limit";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 64 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tailsweep::model
