// Test helper: runs a function in a forked child that has lowered resource
// limits and, when the tests run as root, has switched to uid/gid 65534
// ("nobody"), which clears every capability. This exercises the error paths
// of the platform layer for real, without touching the test process itself.
#pragma once

#include <grp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace lauv::platform::test_support {

struct ChildOutcome {
  bool exited_normally = false;
  int exit_code = -1;
  std::string output;  ///< what the function returned, or a setup failure ("SETUP: ...")
};

/// Forks, runs `fn` in the child and returns what it returned, through a pipe.
/// The child ends with _exit, so nothing of the test process runs twice.
inline ChildOutcome run_in_child(const std::function<std::string()>& fn) {
  ChildOutcome outcome;
  int fds[2];
  if (pipe(fds) != 0) {
    outcome.output = std::string("SETUP: pipe: ") + std::strerror(errno);
    return outcome;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    outcome.output = std::string("SETUP: fork: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return outcome;
  }
  if (pid == 0) {
    close(fds[0]);
    const std::string out = fn();
    const char* p = out.data();
    std::size_t left = out.size();
    while (left > 0) {
      const ssize_t n = write(fds[1], p, left);
      if (n <= 0)
        break;
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0) {
      outcome.output.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  outcome.exited_normally = WIFEXITED(status);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

/// As run_in_child, but the child first sets each (RLIMIT_*, value) as soft
/// and hard limit and, if root, drops to nobody (no capabilities left).
inline ChildOutcome run_unprivileged(const std::vector<std::pair<int, rlim_t>>& limits,
                                     const std::function<std::string()>& fn) {
  return run_in_child([&]() -> std::string {
    for (const auto& [resource, value] : limits) {
      const rlimit lim{value, value};
      if (setrlimit(static_cast<__rlimit_resource_t>(resource), &lim) != 0) {
        return "SETUP: setrlimit(" + std::to_string(resource) + "): " + std::strerror(errno);
      }
    }
    if (geteuid() == 0) {
      constexpr uid_t kNobody = 65534;
      if (setgroups(0, nullptr) != 0 || setresgid(kNobody, kNobody, kNobody) != 0 ||
          setresuid(kNobody, kNobody, kNobody) != 0) {
        return std::string("SETUP: dropping to nobody: ") + std::strerror(errno);
      }
    }
    return fn();
  });
}

}  // namespace lauv::platform::test_support
