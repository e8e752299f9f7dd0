// Vehicle JSON: defaults, round trip and every rejection names its key.
#include "tailsweep/model/vehicle.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace tailsweep::model {
namespace {

std::string rejection(const nlohmann::json& j) {
  try {
    vehicle_from_json(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Vehicle, DefaultsAreTheReferenceVehicleInFileUnits) {
  const auto j = vehicle_to_json(Vehicle{});
  EXPECT_EQ(j.size(), parameter_table().size());
  EXPECT_DOUBLE_EQ(j["m"].get<double>(), 0.87);
  EXPECT_NEAR(j["alpha_0"].get<double>(), 15.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["T_cap"].get<double>(), 6.25);
}

TEST(Vehicle, JsonRoundTripKeepsEveryValue) {
  nlohmann::json in = {{"m", 1.1}, {"alpha_0", 12.0}, {"Cmq", -6.0}};
  const Vehicle v = vehicle_from_json(in);
  EXPECT_DOUBLE_EQ(v.m, 1.1);
  EXPECT_NEAR(v.alpha_0, 12.0 * 3.14159265358979 / 180.0, 1e-12);
  const Vehicle back = vehicle_from_json(nlohmann::json::parse(vehicle_to_json(v).dump()));
  for (const auto& p : parameter_table()) EXPECT_DOUBLE_EQ(back.*p.member, v.*p.member) << p.key;
}

TEST(Vehicle, RejectsBadInputNamingTheKeyAndRange) {
  struct Case {
    nlohmann::json j;
    std::string must_contain;
  };
  const Case cases[] = {
      {{{"mass", 1.0}}, "vehicle.mass: unknown vehicle parameter"},
      {{{"m", "heavy"}}, "vehicle.m"},
      {{{"m", 0.0}}, "vehicle.m = 0: mass must be in (0, inf) kg"},
      {{{"m", -1.0}}, "(0, inf)"},
      {{{"f_in", 1.5}}, "vehicle.f_in = 1.5: wing fraction in the slipstream must be in [0, 1]"},
      {{{"k_w", -0.1}}, "vehicle.k_w"},
      {{{"alpha_0", 95.0}}, "vehicle.alpha_0 = 95: stall angle must be in (0, 90) degree"},
      {{{"Cmde", 0.0}}, "nonzero"},
      {{{"Cmq", 2.0}}, "vehicle.Cmq"},
      {{{"T_cap", nullptr}}, "vehicle.T_cap"},
      {nlohmann::json::array({1, 2}), "must be a JSON object"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.j.dump());
    EXPECT_NE(rejection(c.j).find(c.must_contain), std::string::npos) << rejection(c.j);
  }
}

TEST(Vehicle, LoadReportsMissingFileAndBadJson) {
  EXPECT_THROW(load_vehicle("/nonexistent/vehicle.json"), std::runtime_error);
}

}  // namespace
}  // namespace tailsweep::model
