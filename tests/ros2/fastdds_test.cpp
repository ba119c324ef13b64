// The daemon's ROS 2 topics read by eProsima Fast DDS, the middleware of
// ROS 2's default rmw (rmw_fastrtps), from types fastddsgen made of the same
// ROS 2 IDL, and the Fast DDS profile shipped for ROS 2 nodes
// (config/fastdds/vehicle-local.xml): another DDS implementation than ours
// finds the daemon on loopback, takes every stream, and moves the thruster
// through the ROS 2 command topic.
#include <gtest/gtest.h>
#include <sys/types.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv::ros2 {
namespace {

using nlohmann::json;
using namespace test_support;
using namespace std::chrono_literals;

/// The local addresses ("0100007F:F5C6", /proc/net/udp's hex) of the UDP
/// sockets process `pid` holds, IPv4 and IPv6.
std::vector<std::string> udp_local_addresses(pid_t pid) {
  std::set<std::string> inodes;
  const std::filesystem::path fds = "/proc/" + std::to_string(pid) + "/fd";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(fds, ec)) {
    const std::string target = std::filesystem::read_symlink(e.path(), ec).string();
    if (target.rfind("socket:[", 0) == 0)
      inodes.insert(target.substr(8, target.size() - 9));
  }
  std::vector<std::string> addresses;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::istringstream in(read_text(table));
    std::string line;
    std::getline(in, line);  // sl local_address rem_address st ... inode
    while (std::getline(in, line)) {
      std::istringstream f(line);
      std::vector<std::string> cols;
      for (std::string c; f >> c;)
        cols.push_back(c);
      if (cols.size() > 9 && inodes.count(cols[9]) > 0)
        addresses.push_back(cols[1]);
    }
  }
  return addresses;
}

TEST(Ros2FastDds, AFastDdsNodeReadsEveryStreamAndMovesTheThruster) {
  TestDir dir;
  constexpr int kDomain = 225;
  std::string text = with_acoustics_at_surface(with_dds(default_config_text(), kDomain), dir);
  text = set_key(text, "  ros2:", "true");
  const auto config = dir.write("config.yaml", text);
  LaunchOptions d;
  d.args = {"--config", config.string(), "--duration", "12"};
  DaemonProcess daemon(dir.path(), d);
  ASSERT_TRUE(daemon.wait_for_log("ready:", 30s)) << daemon.err();
  LaunchOptions n;
  n.exe = FASTDDS_NODE_EXE;
  n.name = "fastdds_ros2_node";
  // Under ASan: libfastrtps 2.9's statistics readers are freed with the
  // wrong size (new-delete-type-mismatch inside the library, at teardown).
  const char* asan = std::getenv("ASAN_OPTIONS");
  n.env = {
      {"FASTRTPS_DEFAULT_PROFILES_FILE", LAUV_SOURCE_DIR "/config/fastdds/vehicle-local.xml"},
      {"ASAN_OPTIONS", std::string(asan != nullptr ? asan : "") + ":new_delete_type_mismatch=0"}};
  n.args = {
      "--domain", std::to_string(kDomain), "--vehicle", "lauv_1", "--seconds", "9", "--thrust",
      "0.5"};
  DaemonProcess node(dir.path(), n);
  // With the shipped profile its sockets are unicast on 127.0.0.1 only.
  std::this_thread::sleep_for(3s);
  const std::vector<std::string> sockets = udp_local_addresses(node.pid());
  EXPECT_FALSE(sockets.empty());
  for (const std::string& a : sockets)
    EXPECT_EQ(a.substr(0, 9), "0100007F:") << "a socket on " << a;
  const auto ns = node.wait(60s);
  ASSERT_TRUE(ns && ns->exited && ns->code == 0) << node.err();
  const auto ds = daemon.wait(60s);
  ASSERT_TRUE(ds && ds->exited && ds->code == 0) << daemon.err();

  const json r = json::parse(node.out());
  for (const char* topic :
       {"/lauv_1/imu", "/lauv_1/pressure", "/lauv_1/gps/fix", "/lauv_1/echo_sounder",
        "/lauv_1/dvl/twist", "/lauv_1/ctd", "/lauv_1/lbl", "/lauv_1/thruster/state",
        "/lauv_1/fins/state", "/lauv_1/odometry/truth", "/tf", "/clock"}) {
    EXPECT_GT(r["topics"][topic].get<int>(), 0) << topic << ": " << r.dump();
  }
  EXPECT_GT(r["clock_s"].get<double>(), 1.0) << r.dump();
  // The thruster state it read back says the command it wrote was applied.
  EXPECT_EQ(r["thruster_max_command"].get<double>(), 0.5) << r.dump();
  EXPECT_GT(r["thruster_max_rpm"].get<double>(), 100.0) << r.dump();
  EXPECT_EQ(daemon.out().find("commands 0 accepted"), std::string::npos) << daemon.out();
}

}  // namespace
}  // namespace lauv::ros2
