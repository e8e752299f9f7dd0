tailsweep_layer(model
  SOURCES src/json_file.cpp src/vehicle.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
