#include "lauv/autopilot/controller_file.hpp"

#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"
#include "lauv/model/vehicle_file.hpp"

namespace lauv::autopilot {

ControllerConfig parse_controller(std::string_view yaml, const std::string& source) {
  model::ConfigOrigin origin;
  origin.file = source;
  ControllerConfig c;
  model::ConfigReader::read(yaml, c, origin);
  model::ConfigValidator::validate(c, origin);
  return c;
}

ControllerConfig load_controller_file(const std::filesystem::path& path) {
  model::ConfigOrigin origin;
  ControllerConfig c;
  model::ConfigReader::read_file(path, "controller file", c, origin);
  model::ConfigValidator::validate(c, origin);
  return c;
}

ControllerChoice choose_controller(const Mission& mission, const std::filesystem::path& option,
                                   const std::filesystem::path& vehicle_file) {
  ControllerChoice choice;
  choice.gains_from = "the compiled-in LAUV defaults";
  const std::filesystem::path file = !option.empty() ? option : mission.controller;
  if (!file.empty()) {
    choice.config = load_controller_file(file);
    choice.gains_from = file.string();
  }
  choice.plant_from = choice.gains_from;
  if (!vehicle_file.empty()) {
    choice.config.plant = PlantModel::from_vehicle(model::load_vehicle_file(vehicle_file));
    choice.plant_from = vehicle_file.string();
  }
  return choice;
}

}  // namespace lauv::autopilot
