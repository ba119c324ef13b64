#include "lauv/cli/command_line.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lauv/dds/domain.hpp"
#include "lauv/drivers/topic_catalogue.hpp"

namespace lauv::cli {

void use_conventions(CLI::App& app, const std::string& codes) {
  app.option_defaults()->always_capture_default();
  app.footer("Exit codes: " + codes + " (docs/cli.md).");
}

namespace {

/// Thrown by input_file() and output_file() from inside CLI11's parse: a
/// FileError is a ParseError CLI11 does not catch in a validator, so it
/// leaves parse() with its own exit code.
[[noreturn]] void throw_file_error(const std::string& message, ExitCode code) {
  throw CLI::FileError(message, static_cast<int>(code));
}

bool is_file_error(int code) {
  return code == kExitNoInput || code == kExitCantCreate;
}

std::string program_name(const CLI::App& app) {
  const CLI::App* top = &app;
  while (top->get_parent() != nullptr)
    top = top->get_parent();
  return top->get_name();
}

// A required option has no default to show ("--thrust FLOAT=0 REQUIRED"
// would say there is one), nor has a list that starts empty ("=[]").
void hide_defaults_that_are_none(CLI::App& app) {
  for (CLI::Option* o : app.get_options())
    if (o->get_required() || o->get_default_str() == "[]")
      o->default_str("");
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    hide_defaults_that_are_none(*sub);
}

}  // namespace

std::optional<int> parse(CLI::App& app, int argc, const char* const* argv) {
  hide_defaults_that_are_none(app);
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help: CLI11 prints it
      app.exit(e);
      return kExitOk;
    }
    const std::string name = program_name(app);
    // CLI11 checks required options before unknown ones; a typo of an
    // option is the problem to name, not the option it left missing.
    const std::vector<std::string> unknown = app.remaining(true);
    if (!unknown.empty() && !is_file_error(e.get_exit_code())) {
      std::string list;
      for (const std::string& u : unknown)
        list += (list.empty() ? "" : " ") + u;
      std::fprintf(stderr, "%s: %s: %s\nRun with --help for the options.\n", name.c_str(),
                   unknown.size() > 1 ? "unknown arguments" : "unknown argument", list.c_str());
      return kExitUsage;
    }
    std::fprintf(stderr, "%s: %s\nRun with --help for the options.\n", name.c_str(), e.what());
    return is_file_error(e.get_exit_code()) ? e.get_exit_code() : kExitUsage;
  }
}

CLI::Validator finite_within(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double x = 0;
        try {
          std::size_t used = 0;
          x = std::stod(text, &used);
          if (used != text.size())
            return "'" + text + "' is not a number";
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        if (!std::isfinite(x) || x < lo || x > hi)
          return "'" + text + "' is not within [" + CLI::detail::to_string(lo) + ", " +
                 CLI::detail::to_string(hi) + "]";
        return {};
      },
      "FINITE in [" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]");
}

CLI::Validator domain_id() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        unsigned long long id = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, id);
        if (text.empty() || ec != std::errc() || ptr != end)
          return "'" + text + "' is not a DDS domain id (0.." + std::to_string(dds::kMaxDomainId) +
                 ")";
        const std::string problem = dds::domain_id_problem(id);
        return problem.empty() ? "" : "domain id " + text + " " + problem;
      },
      "0.." + std::to_string(dds::kMaxDomainId), "domain id");
}

CLI::Validator vehicle_name() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string problem = drivers::vehicle_name_problem(text);
        return problem.empty() ? "" : "vehicle name '" + text + "' " + problem;
      },
      "", "vehicle name");
}

CLI::Validator input_file(const std::string& option, EmptyValue empty) {
  return CLI::Validator(
      [option, empty](std::string& text) -> std::string {
        if (text.empty() && empty == EmptyValue::kMeansBuiltIn)
          return "";
        std::error_code ec;
        const std::filesystem::path path(text);
        if (!std::filesystem::exists(path, ec))
          throw_file_error(option + ": " + text + ": no such file", kExitNoInput);
        if (std::filesystem::is_directory(path, ec))
          throw_file_error(option + ": " + text + ": a directory, not a file", kExitNoInput);
        std::ifstream probe(path);
        if (!probe)
          throw_file_error(option + ": " + text + ": cannot be read: " + std::strerror(errno),
                           kExitNoInput);
        return "";
      },
      "", "input file");
}

CLI::Validator security_directory(const std::string& option) {
  return CLI::Validator(
      [option](std::string& text) -> std::string {
        std::error_code ec;
        if (!std::filesystem::is_directory(text, ec))
          throw_file_error(option + ": " + text + ": no such directory", kExitNoInput);
        const std::string problem = dds::security_problem(dds::security_files_in(text));
        if (!problem.empty())
          throw_file_error(option + ": " + text + ": " + problem, kExitNoInput);
        return "";
      },
      "", "identity directory");
}

CLI::Option* add_security_option(CLI::App& app, dds::SecurityFiles& files) {
  return app
      .add_option_function<std::string>(
          "--security",
          [&files](const std::string& directory) { files = dds::security_files_in(directory); },
          "DDS Security: this process's identity directory (scripts/lauvsim-pki issue; "
          "docs/security.md); none: off")
      ->type_name("DIR")
      ->check(security_directory("--security"));
}

CLI::Validator output_file(const std::string& option) {
  return CLI::Validator(
      [option](std::string& text) -> std::string {
        // Opened for appending, so that a file that exists keeps its content
        // until the program writes it; one that did not is created now.
        std::ofstream probe(text, std::ios::app);
        if (!probe)
          throw_file_error(option + ": " + text + ": cannot be created: " + std::strerror(errno),
                           kExitCantCreate);
        return "";
      },
      "", "output file");
}

}  // namespace lauv::cli
