// lauvsim: command-line analysis of the LAUV model (shared/spec/lauv-model.md).
// Exit codes: 0 ok, 1 the analysis cannot answer, 2 usage error, 78 invalid vehicle file.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "lauv/model/vehicle_file.hpp"

int main(int argc, char** argv) {
  using namespace lauv::tools;
  CLI::App app{"lauvsim: analysis tools for the LAUV vehicle model (shared/spec/lauv-model.md)"};
  app.require_subcommand(1, 1);
  app.footer(
      "Exit codes: 0 ok, 1 the analysis cannot answer, 2 usage error, 78 invalid vehicle file.");
  add_trim_command(app);
  add_stability_command(app);
  add_simulate_command(app);
  add_record_info_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, or the error and a hint
    return code == 0 ? kExitOk : kExitUsage;
  } catch (const lauv::model::VehicleFileError& e) {
    std::cerr << "lauvsim: invalid vehicle file: " << e.what() << "\n";
    return kExitConfig;
  } catch (const CommandFailed& e) {
    std::cerr << "lauvsim: " << e.what() << "\n";
    return kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "lauvsim: error: " << e.what() << "\n";
    return kExitFailed;
  }
  return kExitOk;
}
