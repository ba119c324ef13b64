// A program run through the shell to its end, its standard output kept: for
// tests that judge what a command prints (the node.js judges, lauvsim's
// subcommands).
#pragma once

#include <stdio.h>
#include <sys/wait.h>

#include <string>

namespace lauv::test_support {

struct CommandOutput {
  int exit_code = -1;  // -1: it could not be run, or a signal ended it
  std::string out;     // its standard output, whole
};

/// Runs `command` through the shell to its end.
inline CommandOutput run_command(const std::string& command) {
  CommandOutput r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr)
    return r;
  char buf[65536];
  for (std::size_t n = 0; (n = fread(buf, 1, sizeof buf, p)) > 0;)
    r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace lauv::test_support
