// lauvsim: command-line analysis of the LAUV model (shared/spec/lauv-model.md).
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/cli/exit_code.hpp"
#include "lauv/dds/dds_error.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "lauv/model/yaml_reader.hpp"

int main(int argc, char** argv) {
  using namespace lauv::tools;
  CLI::App app{
      "lauvsim: analysis tools for the LAUV vehicle model (shared/spec/lauv-model.md), "
      "recording and fitting of the drivers' streams, fault injection into a running "
      "lauvsimd, and campaigns of many runs",
      "lauvsim"};
  lauv::cli::use_conventions(app,
                             "0 ok, 1 the analysis cannot answer (fault: not confirmed; "
                             "campaign: a run could not be made; record: nothing recorded), 64 "
                             "usage, 66 no such input file, 69 DDS unavailable, 73 the "
                             "recording cannot be created, 78 invalid vehicle or campaign file");
  app.require_subcommand(1, 1);
  add_trim_command(app);
  add_stability_command(app);
  add_simulate_command(app);
  add_record_command(app);
  add_record_info_command(app);
  add_fit_timing_command(app);
  add_fit_noise_command(app);
  add_fault_command(app);
  add_campaign_command(app);
  // The subcommands run from parse(): their errors leave it as exceptions.
  try {
    if (const std::optional<int> code = lauv::cli::parse(app, argc, argv))
      return *code;
  } catch (const lauv::model::VehicleFileError& e) {
    std::cerr << "lauvsim: invalid vehicle file: " << e.what() << "\n";
    return kExitConfig;
  } catch (const lauv::model::ConfigFileError& e) {
    std::cerr << "lauvsim: invalid file: " << e.what() << "\n";
    return kExitConfig;
  } catch (const CommandFailed& e) {
    std::cerr << "lauvsim: " << e.what() << "\n";
    return kExitFailed;
  } catch (const lauv::dds::DdsError& e) {
    std::cerr << "lauvsim: DDS unavailable: " << e.what() << "\n";
    return lauv::cli::kExitUnavailable;
  } catch (const std::exception& e) {
    std::cerr << "lauvsim: error: " << e.what() << "\n";
    return kExitFailed;
  }
  return kExitOk;
}
