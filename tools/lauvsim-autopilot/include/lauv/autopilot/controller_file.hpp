// The controller file: what the example autopilot needs to fly one kind of
// vehicle, i.e. the gains of every loop (ControlGains, control_laws.hpp) and
// what it knows of the plant (PlantModel, plant_model.hpp). YAML, read
// strictly like every other lauvsim file: an unknown, duplicate or
// mistyped key, a number out of its range (a gain of the wrong sign) or a
// broken rule is a model::ConfigFileError "file:line: key: problem" (exit 78).
// Every key is optional; the defaults are the LAUV's, and
// config/missions/lauv-controller.yaml writes them all out.
//
// Which controller the autopilot flies with (choose_controller): the file of
// --controller, else the file the mission's `controller` key names (relative
// to the mission), else the compiled-in LAUV defaults; a --vehicle-file then
// replaces the plant section with the vehicle file's numbers.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "lauv/autopilot/control_laws.hpp"
#include "lauv/autopilot/mission.hpp"
#include "lauv/autopilot/plant_model.hpp"

namespace lauv::autopilot {

struct ControllerConfig {
  std::string name = "LAUV";  // the vehicle the numbers are for
  ControlGains gains;
  PlantModel plant;
};

template <class A>
void serialize(A& a, ControllerConfig& c) {
  a.field("name", c.name, {.doc = "the vehicle these numbers are for (the start-up line says it)"});
  serialize(a, c.gains);
  a.section("plant", c.plant,
            {.doc = "what the feed-forward, the speed from the rpm and the fin limit know of the "
                    "vehicle; --vehicle-file replaces this section"});
}

/// Parses controller YAML; `source` names it in errors. Throws model::ConfigFileError.
ControllerConfig parse_controller(std::string_view yaml, const std::string& source);
/// Reads, parses and validates a controller file. Throws model::ConfigFileError.
ControllerConfig load_controller_file(const std::filesystem::path& path);

/// The controller a run flies with, and where its parts came from.
struct ControllerChoice {
  ControllerConfig config;
  std::string gains_from;  // a file, or "the compiled-in LAUV defaults"
  std::string plant_from;  // the same, or the vehicle file
};

/// `option` (--controller; empty: none) wins over the mission's controller
/// key; with neither, the compiled-in defaults. A non-empty `vehicle_file`
/// replaces the plant (PlantModel::from_vehicle). Throws model::ConfigFileError
/// (model::VehicleFileError for the vehicle file).
ControllerChoice choose_controller(const Mission& mission, const std::filesystem::path& option,
                                   const std::filesystem::path& vehicle_file);

}  // namespace lauv::autopilot
