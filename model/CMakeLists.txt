tailsweep_layer(model
  SOURCES src/vehicle.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
