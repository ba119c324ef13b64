// The exit codes of every lauvsim program, one table (docs/cli.md): the
// sysexits.h numbers where one fits, so that a systemd unit
// (RestartPreventExitStatus=), a script or a campaign reads a code the same
// way from every binary. tests/tools/cli_conventions_test.py holds each program
// to the table in docs/cli.md.
#pragma once

namespace lauv::cli {

enum ExitCode : int {
  /// What was asked was done: the run finished, the mission was complete, the
  /// abort confirmed, the analysis answered, --help printed.
  kExitOk = 0,
  /// The program ran, but what was asked did not happen: a mission failed, an
  /// abort was not confirmed, an analysis has no answer, a run stopped on an error.
  kExitFailed = 1,
  /// EX_USAGE: the command line is wrong: an unknown option, a missing or bad
  /// value (a domain id out of range, a vehicle name DDS cannot carry).
  kExitUsage = 64,
  /// EX_NOINPUT: a file named on the command line does not exist or cannot be read.
  kExitNoInput = 66,
  /// EX_UNAVAILABLE: something the program needs is not there: DDS cannot
  /// start (no such interface, ports taken), real time required and refused.
  kExitUnavailable = 69,
  /// EX_CANTCREAT: an output file (a recording, a trace, a JSON summary) cannot be created.
  kExitCantCreate = 73,
  /// EX_TEMPFAIL: not now: another simulator writes the daemon's topics on
  /// its DDS domain (it may go; a later start may succeed).
  kExitTempFail = 75,
  /// EX_CONFIG: a file's content is wrong (syntax, an unknown key, a value out
  /// of range, a file it names missing).
  kExitConfig = 78,
};

}  // namespace lauv::cli
