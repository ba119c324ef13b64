/* The system-call filter check of the container tests (tests/system): run
 * once as a unit with lauvsimd.service's sandbox and once outside it, it makes
 * one call that lauvsimd.service's SystemCallFilter= forbids (ptrace, in
 * @debug, which @system-service leaves out) although an unprivileged process
 * may make it, and one that the filter allows, and prints each result:
 *   ptrace: ok | ptrace: <errno name>
 *   getpid: ok
 * Linked statically, so it runs in the container whatever is installed. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/ptrace.h>
#include <unistd.h>

static const char* errno_name(int err) {
  switch (err) {
    case EPERM: return "EPERM";
    case EACCES: return "EACCES";
    case ENOSYS: return "ENOSYS";
    default: return strerror(err);
  }
}

int main(void) {
  /* PTRACE_TRACEME asks the parent to trace this process: allowed to any
   * process whose parent may trace it, so only a filter refuses it here. */
  if (ptrace(PTRACE_TRACEME, 0, NULL, NULL) == 0)
    printf("ptrace: ok\n");
  else
    printf("ptrace: %s\n", errno_name(errno));
  printf("getpid: %s\n", getpid() > 0 ? "ok" : "failed");
  return 0;
}
