#include "lauv/platform/systemd_notify.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <string>

namespace lauv::platform {
namespace {

// Sets (or unsets) an environment variable for one test, restoring it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name))
      old_ = old;
    if (value) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// What systemd does: a unix datagram socket that receives the notifications.
class NotifyListener {
 public:
  NotifyListener() {
    char tmpl[] = "/tmp/lauv-notify-XXXXXX";
    dir_ = mkdtemp(tmpl);
    path_ = dir_ + "/notify.sock";
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof addr.sun_path - 1);
    bound_ = bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~NotifyListener() {
    close(fd_);
    unlink(path_.c_str());
    rmdir(dir_.c_str());
  }
  bool bound() const { return bound_; }
  const std::string& path() const { return path_; }

  // The next datagram already queued, without waiting: sd_notify's sendmsg on a
  // unix datagram socket has delivered it by the time the call returns.
  std::optional<std::string> take() {
    char buf[4096];
    const ssize_t n = recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n < 0)
      return std::nullopt;
    return std::string(buf, static_cast<std::size_t>(n));
  }

 private:
  std::string dir_;
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

TEST(SystemdNotifier, SendsReadyStatusWatchdogAndStopping) {
  NotifyListener systemd;
  ASSERT_TRUE(systemd.bound());
  ScopedEnv socket("NOTIFY_SOCKET", systemd.path().c_str());
  auto n = SystemdNotifier::from_environment();
  ASSERT_TRUE(n.ok()) << n.error().message;
  EXPECT_TRUE(n->enabled());
  EXPECT_EQ(n->socket(), systemd.path());

  ASSERT_TRUE(n->ready().ok());
  EXPECT_EQ(systemd.take(), "READY=1");
  ASSERT_TRUE(n->status("running at 100 Hz, 0 deadline misses").ok());
  EXPECT_EQ(systemd.take(), "STATUS=running at 100 Hz, 0 deadline misses");
  ASSERT_TRUE(n->watchdog().ok());
  EXPECT_EQ(systemd.take(), "WATCHDOG=1");
  ASSERT_TRUE(n->stopping().ok());
  EXPECT_EQ(systemd.take(), "STOPPING=1");
  EXPECT_EQ(systemd.take(), std::nullopt);  // nothing more was sent
  // The environment is left for later calls (unset_environment = 0).
  ASSERT_NE(std::getenv("NOTIFY_SOCKET"), nullptr);
  EXPECT_EQ(std::string(std::getenv("NOTIFY_SOCKET")), systemd.path());
}

TEST(SystemdNotifier, StatusCannotInjectAssignments) {
  NotifyListener systemd;
  ASSERT_TRUE(systemd.bound());
  ScopedEnv socket("NOTIFY_SOCKET", systemd.path().c_str());
  auto n = SystemdNotifier::from_environment();
  ASSERT_TRUE(n.ok());
  ASSERT_TRUE(n->status("two\nlines\nREADY=1").ok());
  EXPECT_EQ(systemd.take(), "STATUS=two lines READY=1");
}

TEST(SystemdNotifier, NoOpWithoutNotifySocket) {
  NotifyListener systemd;  // listening, but nobody told the process where
  ScopedEnv socket("NOTIFY_SOCKET", nullptr);
  auto n = SystemdNotifier::from_environment();
  ASSERT_TRUE(n.ok());
  EXPECT_FALSE(n->enabled());
  EXPECT_TRUE(n->ready().ok());
  EXPECT_TRUE(n->status("x").ok());
  EXPECT_TRUE(n->watchdog().ok());
  EXPECT_TRUE(n->stopping().ok());
  EXPECT_EQ(systemd.take(), std::nullopt);
}

TEST(SystemdNotifier, UnreachableSocketIsAClearError) {
  ScopedEnv socket("NOTIFY_SOCKET", "/nonexistent/lauv/notify.sock");
  auto n = SystemdNotifier::from_environment();
  ASSERT_TRUE(n.ok());
  const Status s = n->ready();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("READY=1"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("/nonexistent/lauv/notify.sock"), std::string::npos);
}

TEST(SystemdNotifier, WatchdogIntervalFromTheEnvironment) {
  ScopedEnv usec("WATCHDOG_USEC", "3000000");
  {
    ScopedEnv pid("WATCHDOG_PID", nullptr);  // no PID: meant for us
    auto n = SystemdNotifier::from_environment();
    ASSERT_TRUE(n.ok()) << n.error().message;
    EXPECT_EQ(n->watchdog_timeout(), std::chrono::seconds(3));
    EXPECT_EQ(n->watchdog_ping_interval(), std::chrono::milliseconds(1500));
    EXPECT_NE(std::getenv("WATCHDOG_USEC"), nullptr);  // left in place
  }
  {
    const std::string me = std::to_string(getpid());
    ScopedEnv pid("WATCHDOG_PID", me.c_str());
    auto n = SystemdNotifier::from_environment();
    ASSERT_TRUE(n.ok());
    EXPECT_EQ(n->watchdog_timeout(), std::chrono::seconds(3));
  }
  {
    const std::string other = std::to_string(getpid() + 1);
    ScopedEnv pid("WATCHDOG_PID", other.c_str());  // for another process
    auto n = SystemdNotifier::from_environment();
    ASSERT_TRUE(n.ok());
    EXPECT_EQ(n->watchdog_timeout(), std::nullopt);
    EXPECT_EQ(n->watchdog_ping_interval(), std::nullopt);
  }
}

TEST(SystemdNotifier, NoWatchdogWhenUnsetAndErrorWhenMalformed) {
  {
    ScopedEnv usec("WATCHDOG_USEC", nullptr);
    auto n = SystemdNotifier::from_environment();
    ASSERT_TRUE(n.ok());
    EXPECT_EQ(n->watchdog_timeout(), std::nullopt);
  }
  for (const char* bad : {"abc", "0", "-5"}) {
    ScopedEnv usec("WATCHDOG_USEC", bad);
    ScopedEnv pid("WATCHDOG_PID", nullptr);
    auto n = SystemdNotifier::from_environment();
    ASSERT_FALSE(n.ok()) << bad;
    EXPECT_NE(n.error().message.find(std::string("WATCHDOG_USEC='") + bad + "'"), std::string::npos)
        << n.error().message;
  }
}

}  // namespace
}  // namespace lauv::platform
