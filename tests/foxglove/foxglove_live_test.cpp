// lauvsim-foxglove between a running lauvsimd and Foxglove's own client
// (tests/foxglove/ws_client.mjs: @foxglove/ws-protocol over `ws`, every
// message decoded with the advertised schema by Foxglove's IDL packages or
// checked against @foxglove/schemas). Each test runs the real processes:
// the daemon in fast mode, the server, one or more clients; and what bad
// clients do (stall, vanish, send nonsense) costs only themselves.
// Node or the packages missing is a failure with the fix in its message.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/drivers/device_profile.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/idl/idl_schema.hpp"
#include "node_judge.hpp"
#include "test_dir.hpp"

namespace lauv::foxglove {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace test_support;
using namespace std::chrono_literals;

void require_node() {
  ASSERT_EQ(std::system("command -v node >/dev/null 2>&1"), 0)
      << "node is not installed: run scripts/install-deps (Debian packages nodejs, npm)";
  for (const char* package : {"@foxglove/ws-protocol", "ws", "@foxglove/omgidl-parser",
                              "@foxglove/omgidl-serialization", "@foxglove/schemas", "ajv"})
    ASSERT_TRUE(fs::exists(fs::path(npm_dir()) / "node_modules" / package))
        << package << " is not installed in " << npm_dir() << ": run scripts/install-deps";
}

/// lauvsimd in fast mode at `speed` × real time for `duration` s, on `domain`,
/// with a fault on its CTD every second (so that its faults topic has samples).
std::unique_ptr<DaemonProcess> start_daemon(const TestDir& dir, int domain, const std::string& name,
                                            const std::string& vehicle, double speed,
                                            double duration,
                                            const std::vector<std::string>& extra = {}) {
  std::string text = with_acoustics_at_surface(with_dds(fast_config_text(), domain), dir);
  text = replace_once(text, "name: lauv_1", "name: " + vehicle);
  const fs::path config = dir.write(name + ".yaml", text);
  std::string faults = "faults:\n";
  for (int t = 1; t < duration; ++t)
    faults += "  - {t: " + std::to_string(t) + ", duration: 0.5, vehicle: " + vehicle +
              ", kind: dropout, device: ctd}\n";
  const fs::path scenario = dir.write(name + "-faults.yaml", faults);
  LaunchOptions o;
  o.name = name;
  o.args = {"--config",       config.string(),
            "--speed",        std::to_string(speed),
            "--duration",     std::to_string(duration),
            "--scenario",     scenario.string(),
            "--json-summary", (dir / (name + ".json")).string()};
  o.args.insert(o.args.end(), extra.begin(), extra.end());
  return std::make_unique<DaemonProcess>(dir.path(), o);
}

struct Server {
  std::unique_ptr<DaemonProcess> process;
  std::string url;
};

/// lauvsim-foxglove on `domain`, any free port; waits for its "serving" line.
Server start_server(const TestDir& dir, int domain, std::vector<std::string> extra = {}) {
  LaunchOptions o;
  o.exe = LAUVSIM_FOXGLOVE_EXE;
  o.name = "lauvsim-foxglove";
  o.args = {"--domain", std::to_string(domain), "--port", "0", "--duration", "60"};
  o.args.insert(o.args.end(), extra.begin(), extra.end());
  Server s{std::make_unique<DaemonProcess>(dir.path(), o), ""};
  const std::regex serving("serving (ws://127\\.0\\.0\\.1:[0-9]+)");
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  std::smatch m;
  while (std::chrono::steady_clock::now() < deadline && !s.process->poll()) {
    const std::string out = s.process->out();
    if (std::regex_search(out, m, serving)) {
      s.url = m[1];
      break;
    }
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_FALSE(s.url.empty()) << "lauvsim-foxglove did not start:\n" << s.process->err();
  return s;
}

/// ws_client.mjs against `url`, its stdout and stderr in <dir>/<name>.*
std::unique_ptr<DaemonProcess> start_client(const TestDir& dir, const std::string& name,
                                            const std::string& url,
                                            std::vector<std::string> extra) {
  LaunchOptions o;
  o.exe = "/usr/bin/env";
  o.name = name;
  o.args = {"node", LAUV_SOURCE_DIR "/tests/foxglove/ws_client.mjs", npm_dir(), url};
  o.args.insert(o.args.end(), extra.begin(), extra.end());
  return std::make_unique<DaemonProcess>(dir.path(), o);
}

/// The client's summary after it ends; null (and a failure) if it failed.
json summary_of(DaemonProcess& client) {
  const auto st = client.wait(60s);
  EXPECT_TRUE(st && st->exited && st->code == 0) << (st ? st->describe() : "still running") << "\n"
                                                 << client.err();
  const std::string out = client.out();
  if (out.empty())
    return json();
  return json::parse(out, nullptr, false);
}

/// Every per-vehicle topic the daemon publishes samples on, "<vehicle>/<name>":
/// the catalogue's, less the devices the shipped device file does not carry.
std::vector<std::string> daemon_topics(const std::string& vehicle) {
  const drivers::DeviceProfile carried = drivers::load_device_profile(kDeviceFile);
  std::vector<std::string> absent;
  drivers::for_each_type(drivers::Devices{}, [&]<class D>(std::type_identity<D>) {
    if (!carried.sensor<D>())
      absent.emplace_back(D::name);
  });
  std::vector<std::string> out;
  for (const dds::TopicSpec& s : drivers::topic_catalogue())
    if (s.per_vehicle && s.direction == dds::Direction::kDaemonPublishes &&
        std::find(absent.begin(), absent.end(), s.name) == absent.end())
      out.push_back(vehicle + "/" + s.name);
  for (const char* f : {"foxglove/pose", "foxglove/hull"})
    out.push_back(vehicle + "/" + f);
  return out;
}

/// Every per-vehicle topic of the catalogue, both ways (commands too).
std::vector<std::string> all_topics(const std::string& vehicle) {
  std::vector<std::string> out;
  for (const dds::TopicSpec& s : drivers::topic_catalogue())
    if (s.per_vehicle)
      out.push_back(vehicle + "/" + s.name);
  return out;
}

void expect_decoded(const json& c, const std::string& topic, bool within_5s) {
  ASSERT_TRUE(c["channels"].contains(topic)) << topic << " was not advertised";
  const json& ch = c["channels"][topic];
  EXPECT_TRUE(ch["schema_ok"].get<bool>()) << topic << ": " << ch["schema_error"];
  EXPECT_GT(ch["messages"].get<int>(), 0) << topic << ": no message";
  EXPECT_EQ(ch["decoded"], ch["messages"]) << topic << ": " << ch["first_error"];
  if (within_5s && !ch["first_message_ms"].is_null()) {
    EXPECT_LT(ch["first_message_ms"].get<int>(), 5000) << topic;
  }
}

TEST(FoxgloveLive, EveryTopicOfEveryVehicleIsAdvertisedAndDecodesWithItsSchema) {
  require_node();
  TestDir dir;
  constexpr int kDomain = 150;
  auto first = start_daemon(dir, kDomain, "lauvsimd_1", "lauv_1", 1.0, 16);
  Server server = start_server(dir, kDomain);
  ASSERT_FALSE(server.url.empty());
  auto client = start_client(dir, "client", server.url, {"--seconds", "11"});
  ASSERT_TRUE(client->wait_for_log("subscribed", 20s)) << client->err();
  // A second vehicle, from a daemon started later, is advertised when found.
  // Two daemons write two sim clocks on one domain: the second one must be
  // told that this is meant (docs/topics.md, "One simulator per domain").
  std::this_thread::sleep_for(4s);
  auto second =
      start_daemon(dir, kDomain, "lauvsimd_2", "lauv_2", 1.0, 10, {"--allow-other-publishers"});
  const json c = summary_of(*client);
  ASSERT_TRUE(c.is_object()) << client->out();

  EXPECT_EQ(c["serverInfo"]["name"], "lauvsim-foxglove");
  EXPECT_EQ(c["serverInfo"]["capabilities"], json::array({"time"}));
  EXPECT_EQ(c["statuses"], json::array()) << "the server complained about a valid client";
  EXPECT_GT(c["time"]["frames"].get<int>(), 0) << "no sim time";
  for (const std::string& t : all_topics("lauv_1")) {
    ASSERT_TRUE(c["channels"].contains(t)) << t << " was not advertised";
    EXPECT_TRUE(c["channels"][t]["schema_ok"].get<bool>()) << t;
    EXPECT_EQ(c["channels"][t]["encoding"], "cdr") << t;
    EXPECT_EQ(c["channels"][t]["schemaEncoding"], "omgidl") << t;
  }
  for (const std::string& t : daemon_topics("lauv_1"))
    expect_decoded(c, t, true);
  for (const char* t : {"lauvsim/clock", "lauvsim/telemetry", "lauvsim/foxglove/world"})
    expect_decoded(c, t, true);
  // lauv_2 appeared 4 s after the subscriptions, and was served as lauv_1 was.
  for (const std::string& t : daemon_topics("lauv_2")) {
    expect_decoded(c, t, false);
    if (c["channels"].contains(t)) {
      EXPECT_GT(c["channels"][t]["advertised_ms"].get<int>(),
                c["channels"]["lauv_1/imu"]["advertised_ms"].get<int>() + 3000)
          << t;
    }
  }

  // The values are the daemon's: its truth, and the pose made of it.
  const json& truth = c["channels"]["lauv_1/truth"]["last"];
  EXPECT_EQ(truth["header"]["vehicle"], "lauv_1");
  // Each message is stamped with its own sim time, the one in its header.
  for (const char* t : {"lauv_1/truth", "lauv_1/imu", "lauvsim/clock", "lauv_2/depth"}) {
    const json& ch = c["channels"][t];
    EXPECT_EQ(ch["last_timestamp"], ch["last"]["header"]["sim_time_ns"]) << t;
  }
  EXPECT_EQ(truth["position"].size(), 3u);
  const json& pose = c["channels"]["lauv_1/foxglove/pose"]["last"];
  EXPECT_EQ(pose["parent_frame_id"], "ned");
  EXPECT_EQ(pose["child_frame_id"], "lauv_1/base_link");
  EXPECT_EQ(c["channels"]["lauv_2/truth"]["last"]["header"]["vehicle"], "lauv_2");

  for (auto* d : {first.get(), second.get()}) {
    const auto st = d->wait(60s);
    EXPECT_TRUE(st && st->exited && st->code == 0) << d->err();
  }
  server.process->signal(SIGTERM);
  const auto st = server.process->wait(20s);
  EXPECT_TRUE(st && st->exited && st->code == 0) << server.process->err();
  EXPECT_NE(server.process->err().find("found vehicle 'lauv_2'"), std::string::npos);
}

/// The client's local port, as the server's log names it ("127.0.0.1:PORT").
std::string peer_of(const json& summary) {
  return "127.0.0.1:" + std::to_string(summary["local_port"].get<int>());
}

/// "open PORT" from ws_client.mjs's stderr: how the server's log names it.
std::string peer_from_log(const DaemonProcess& client) {
  std::smatch m;
  const std::string err = client.err();
  return std::regex_search(err, m, std::regex("open ([0-9]+)")) ? "127.0.0.1:" + m[1].str() : "?";
}

TEST(FoxgloveLive, ASlowClientLosesItsOldestMessagesAndAKilledOneIsForgottenWhileOthersGetAll) {
  require_node();
  TestDir dir;
  constexpr int kDomain = 151;
  // 10× real time, about 1250 messages a second: a client that stops reading
  // fills the kernel's buffers and its queue of 1024 in about 2 s, so a 6 s
  // stall loses messages while a steady client has 2 s to spare.
  auto daemon = start_daemon(dir, kDomain, "lauvsimd", "lauv_1", 10.0, 130);
  Server server = start_server(dir, kDomain);
  ASSERT_FALSE(server.url.empty());
  auto steady = start_client(dir, "steady", server.url, {"--seconds", "10"});
  auto slow = start_client(dir, "slow", server.url,
                           {"--seconds", "11", "--stall-after", "1", "--stall-for", "6"});
  auto killed = start_client(dir, "killed", server.url, {"--seconds", "60"});
  for (auto* c : {steady.get(), slow.get(), killed.get()})
    ASSERT_TRUE(c->wait_for_log("subscribed", 20s)) << c->err();
  ASSERT_TRUE(slow->wait_for_log("stalled", 20s)) << slow->err();
  std::this_thread::sleep_for(2s);
  const std::string killed_peer = peer_from_log(*killed);
  killed->signal(SIGKILL);
  ASSERT_TRUE(killed->wait(10s));
  // The server forgets it at once and still takes a new client.
  ASSERT_TRUE(server.process->wait_for_log("client " + killed_peer + " left (", 10s))
      << server.process->err();
  auto late = start_client(dir, "late", server.url, {"--seconds", "2"});
  const json l = summary_of(*late);
  ASSERT_TRUE(l.is_object());
  EXPECT_TRUE(l["connected"].get<bool>());
  expect_decoded(l, "lauv_1/imu", true);

  const json s = summary_of(*slow);
  const json c = summary_of(*steady);
  ASSERT_TRUE(s.is_object() && c.is_object());
  // The steady client received every stream to its end, after the stall and the kill.
  for (const std::string& t : daemon_topics("lauv_1"))
    expect_decoded(c, t, true);
  EXPECT_GT(c["channels"]["lauv_1/imu"]["last_message_ms"].get<int>(), 8000);
  // The slow one was served again once it read again, and what it got decodes.
  ASSERT_TRUE(s.contains("resumed_ms"));
  EXPECT_GT(s["channels"]["lauv_1/imu"]["last_message_ms"].get<int>(), s["resumed_ms"].get<int>());
  EXPECT_EQ(s["channels"]["lauv_1/imu"]["errors"], 0);
  server.process->signal(SIGTERM);
  ASSERT_TRUE(server.process->wait(20s));
  const std::string log = server.process->err();
  EXPECT_NE(log.find("client " + peer_of(s) + " reads too slowly"), std::string::npos) << log;
  EXPECT_TRUE(std::regex_search(
      log, std::regex("client " + peer_of(s) +
                      " left \\([^)]*\\): [0-9]+ messages sent, [1-9][0-9]* dropped")))
      << log;
  EXPECT_EQ(log.find("client " + peer_of(c) + " reads too slowly"), std::string::npos) << log;
  EXPECT_TRUE(std::regex_search(
      log,
      std::regex("client " + peer_of(c) + " left \\([^)]*\\): [0-9]+ messages sent, 0 dropped")))
      << log;

  // And the daemon never noticed: every sample written, none refused.
  const auto st = daemon->wait(60s);
  ASSERT_TRUE(st && st->exited && st->code == 0) << daemon->err();
  const json d = json::parse(read_text(dir / "lauvsimd.json"));
  EXPECT_EQ(d["dds"]["write_errors"], 0);
  EXPECT_EQ(d["dds"]["samples_refused_by_queue"], 0);
  EXPECT_EQ(d["telemetry"]["samples_dropped"], 0);
}

TEST(FoxgloveLive, RequestsTheServerCannotHonourGetAnErrorStatusAndTheClientIsStillServed) {
  require_node();
  TestDir dir;
  constexpr int kDomain = 152;
  auto daemon = start_daemon(dir, kDomain, "lauvsimd", "lauv_1", 1.0, 12);
  Server server = start_server(dir, kDomain, {"--max-clients", "1"});
  ASSERT_FALSE(server.url.empty());
  auto client = start_client(dir, "client", server.url, {"--seconds", "5", "--bad-requests"});
  ASSERT_TRUE(client->wait_for_log("subscribed", 20s)) << client->err();
  // One client at most: a second is refused with HTTP 503, and says so.
  auto second = start_client(dir, "second", server.url, {"--seconds", "1"});
  const auto st2 = second->wait(30s);
  EXPECT_TRUE(st2 && st2->exited && st2->code == 1) << second->out() << second->err();
  EXPECT_NE(second->out().find("HTTP 503"), std::string::npos) << second->out();

  const json c = summary_of(*client);
  ASSERT_TRUE(c.is_object());
  std::vector<std::string> messages;
  for (const json& s : c["statuses"])
    messages.push_back(s["message"].get<std::string>() + " (level " +
                       std::to_string(s["level"].get<int>()) + ")");
  const auto has = [&](const std::string& needle) {
    for (const std::string& m : messages)
      if (m.find(needle) != std::string::npos)
        return true;
    return false;
  };
  EXPECT_TRUE(has("subscribe: no channel 999999 (level 2)")) << testing::PrintToString(messages);
  EXPECT_TRUE(has("request refused: not JSON (level 2)")) << testing::PrintToString(messages);
  EXPECT_TRUE(has("op 'getParameters' is not supported")) << testing::PrintToString(messages);
  EXPECT_TRUE(has("\"id\" must be an integer")) << testing::PrintToString(messages);
  EXPECT_TRUE(has("unsubscribe: no subscription 424242 (level 1)"))
      << testing::PrintToString(messages);
  EXPECT_TRUE(has("subscribe: subscription id 0 is in use (level 2)"))
      << testing::PrintToString(messages);
  EXPECT_TRUE(has("is subscribed already (level 2)")) << testing::PrintToString(messages);
  // ... and it was served all along.
  for (const std::string& t : daemon_topics("lauv_1"))
    expect_decoded(c, t, true);
}

TEST(FoxgloveLive, TheLayoutsPanelsReadTopicsAndFieldsTheServerHas) {
  require_node();
  TestDir dir;
  const fs::path idl = dir.write("schema.idl", std::string(idl::schema_text()));
  json topics = json::object();
  for (const dds::TopicSpec& s : drivers::topic_catalogue())
    topics[s.per_vehicle ? "lauv_1/" + std::string(s.name) : std::string(s.name)] = s.idl_name;
  for (const char* t : {"foxglove/pose", "foxglove/fix", "foxglove/hull"})
    topics["lauv_1/" + std::string(t)] = "foxglove";
  topics["lauvsim/foxglove/world"] = "foxglove";
  const fs::path list = dir.write("topics.json", topics.dump());
  LaunchOptions o;
  o.exe = "/usr/bin/env";
  o.name = "check_layout";
  o.args = {"node",       LAUV_SOURCE_DIR "/tests/foxglove/check_layout.mjs",
            npm_dir(),    LAUV_SOURCE_DIR "/config/foxglove/lauvsim-layout.json",
            idl.string(), list.string()};
  DaemonProcess p(dir.path(), o);
  const auto st = p.wait(60s);
  ASSERT_TRUE(st && st->exited && st->code == 0) << p.err();
  const json r = json::parse(p.out());
  EXPECT_EQ(r["problems"], json::array()) << r["problems"].dump(2);
  EXPECT_GE(r["paths"].get<int>(), 10) << "the layout's plots went missing";
}

}  // namespace
}  // namespace lauv::foxglove
