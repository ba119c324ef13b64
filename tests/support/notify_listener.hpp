// What systemd does for a Type=notify unit, for tests: a unix datagram socket
// in a private folder whose path goes into the child's NOTIFY_SOCKET, and a
// receive with a timeout. Each datagram is kept whole with its arrival time.
// (tests/platform has a non-blocking one for in-process sends; the daemon is
// another process, so this one waits.)
#pragma once

#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <string>

namespace lauv::test_support {

struct Notification {
  std::string text;  // e.g. "READY=1", "STATUS=t=1.00s ...", "WATCHDOG=1"
  std::chrono::steady_clock::time_point arrived;
  bool is(const char* assignment) const { return text == assignment; }
  bool starts_with(const char* prefix) const { return text.rfind(prefix, 0) == 0; }
};

class NotifyListener {
 public:
  NotifyListener() {
    char pattern[] = "/tmp/lauvsimd-notify-XXXXXX";  // short: sun_path holds 108 bytes
    if (mkdtemp(pattern) == nullptr)
      return;
    dir_ = pattern;
    path_ = dir_ + "/notify.sock";
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof addr.sun_path - 1);
    bound_ = fd_ >= 0 && bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~NotifyListener() {
    if (fd_ >= 0)
      close(fd_);
    unlink(path_.c_str());
    rmdir(dir_.c_str());
  }
  NotifyListener(const NotifyListener&) = delete;
  NotifyListener& operator=(const NotifyListener&) = delete;

  bool bound() const { return bound_; }
  const std::string& path() const { return path_; }

  /// The next datagram, waiting at most `timeout` for it.
  std::optional<Notification> receive(std::chrono::milliseconds timeout) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0)
      return std::nullopt;
    char buf[4096];
    const ssize_t n = recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n < 0)
      return std::nullopt;
    return Notification{std::string(buf, static_cast<std::size_t>(n)),
                        std::chrono::steady_clock::now()};
  }

  /// Receives until a datagram equal to `assignment` arrives (true) or
  /// `timeout` passes (false); `on_other` gets each datagram before it.
  template <class OnOther>
  bool receive_until(const char* assignment, std::chrono::milliseconds timeout, OnOther on_other) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0)
        return false;
      const auto n = receive(left);
      if (!n)
        return false;
      if (n->is(assignment))
        return true;
      on_other(*n);
    }
  }

 private:
  std::string dir_;
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

}  // namespace lauv::test_support
