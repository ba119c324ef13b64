// The vehicle file: a YAML document holding every VehicleParams field
// (config/vehicles/lauv.yaml is the LAUV). Loading is all-or-nothing: an
// unknown key, a missing key, a wrong type, a non-finite or physically
// impossible value is a VehicleFileError naming the file, the line and the key.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "lauv/model/vehicle_params.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace lauv::model {

/// A bad vehicle file: a ConfigFileError ("file:line: key: problem") of its own
/// type, so callers can tell a vehicle file from the file that named it.
class VehicleFileError : public ConfigFileError {
 public:
  VehicleFileError(std::string file, int line, std::string key, std::string what);
};

/// Reads and validates a vehicle file. Throws VehicleFileError.
VehicleParams load_vehicle_file(const std::filesystem::path& path);

/// Parses and validates vehicle YAML held in memory; `source_name` is used as
/// the file name in errors. Throws VehicleFileError.
VehicleParams parse_vehicle_yaml(std::string_view yaml, const std::string& source_name);

/// Checks a parameter set already in memory (the loader calls this; so can
/// code that edits parameters, e.g. an analysis overriding z_G). Throws
/// VehicleFileError with line 0 and the offending key (the file's dotted key).
/// Checks: every number finite; ρ, g, m, W, B, I_x, I_y, I_z, hull L and d,
/// thruster n_max, time constant and T_max, servo max angle (< 90°) and rate > 0;
/// W = m·g (1e-6 relative); M = M_RB + M_A positive definite; diagonal linear and
/// quadratic damping <= 0; M_uuδs = −x_fin·Z_uuδs and N_uuδr = x_fin·Y_uuδr (1e-6
/// relative), because fin moments are computed as r_i × F_i; r_fin >= 0.
void validate_vehicle_params(const VehicleParams& params, const std::string& source_name);

}  // namespace lauv::model
