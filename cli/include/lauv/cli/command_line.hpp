// lauvsim's command-line conventions, shared by every program (docs/cli.md):
// the usage line names the program (not the path it was started by), --help
// shows every default and the exit codes, an error names the option and the
// problem and exits with the code of exit_code.hpp, and the options every
// DDS program has (domain id, vehicle name, input files) are checked the
// same way everywhere.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "lauv/cli/exit_code.hpp"

namespace lauv::dds {
struct SecurityFiles;  // lauv/dds/security.hpp
}

namespace lauv::cli {

/// Applies the conventions to a program's application: defaults shown in
/// --help, the exit codes `codes` (e.g. "0 mission complete, 1 failed, ...")
/// in its footer. Call before adding options.
void use_conventions(CLI::App& app, const std::string& codes);

/// Parses the command line. Returns the code to exit with now (after --help:
/// kExitOk; after an error, printed to stderr as "<program>: <problem>":
/// kExitUsage, or kExitNoInput / kExitCantCreate for a file), or nullopt when
/// the program should run. An unknown option is reported before a missing
/// required one, so that a typo is named as such.
std::optional<int> parse(CLI::App& app, int argc, const char* const* argv);

/// A number (of seconds, or a factor) that is finite and within [lo, hi]:
/// CLI11's ranges let NaN through, and a huge value would overflow a clock.
CLI::Validator finite_within(double lo, double hi);

/// A DDS domain id Cyclone can use (0..dds::kMaxDomainId).
CLI::Validator domain_id();

/// A vehicle name DDS can carry (drivers::vehicle_name_problem).
CLI::Validator vehicle_name();

/// Whether "" is a value of a file option: the built-in default (a Cyclone
/// profile) or, like any other name, a file that does not exist.
enum class EmptyValue { kIsMissing, kMeansBuiltIn };

/// An input file that exists and can be read; otherwise parse() exits with
/// kExitNoInput, naming `option` and the file.
CLI::Validator input_file(const std::string& option, EmptyValue empty = EmptyValue::kIsMissing);

/// A DDS Security identity directory as scripts/lauvsim-pki issues it, with
/// its six files readable (dds::security_problem); otherwise parse() exits
/// with kExitNoInput, naming `option` and what is missing.
CLI::Validator security_directory(const std::string& option);

/// The option every DDS program has for DDS Security: `--security DIR`, the
/// six files of that identity directory into `files` (dds::security_files_in;
/// not given: `files` stays as it is, off unless a file named some).
CLI::Option* add_security_option(CLI::App& app, dds::SecurityFiles& files);

/// An output file that can be created (it is, empty, if it did not exist);
/// otherwise parse() exits with kExitCantCreate, naming `option` and the file.
/// A program that writes it only at its end learns at its start that it cannot.
CLI::Validator output_file(const std::string& option);

}  // namespace lauv::cli
