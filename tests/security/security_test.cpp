// DDS Security between real processes (docs/security.md): lauvsimd with its
// identity, the example autopilot with a controller's, the bridge and the
// console with theirs, all made by scripts/lauvsim-pki; and participants in
// this process without an identity, with one whose permissions do not grant
// commands, and with permissions signed by a CA the daemon does not trust.
// Each test has its own domain id (202..209).
#include "lauv/dds/security.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "dds_collector.hpp"
#include "eventually.hpp"
#include "lauv/dds/dds_error.hpp"
#include "lauv/msg/actuators.h"
#include "lauv/msg/sensors.h"
#include "shore_link.hpp"
#include "test_dir.hpp"

namespace lauv {
namespace {

using namespace test_support;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

/// Runs a shell command; its exit code.
int shell(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

const std::string kPki = LAUV_SOURCE_DIR "/scripts/lauvsim-pki";

class DdsSecurity : public ::testing::Test {
 protected:
  /// One PKI for the suite: every role, and a rogue PKI for the intruder.
  static void SetUpTestSuite() {
    pki_ = new TestDir;
    const std::string dir = pki_->path().string();
    ASSERT_EQ(shell(kPki + " init " + dir + "/pki >/dev/null"), 0);
    for (const char* role : {"daemon", "controller", "shore", "bridge", "observer"})
      ASSERT_EQ(shell(kPki + " issue " + dir + "/pki " + role + " --role " + role + " >/dev/null"),
                0);
    // The intruder holds the observer's real identity, and permissions that
    // grant it commands, signed by a permissions CA of its own.
    ASSERT_EQ(shell(kPki + " init " + dir + "/rogue >/dev/null"), 0);
    ASSERT_EQ(shell(kPki + " issue " + dir + "/rogue observer --role controller >/dev/null"), 0);
    const fs::path intruder = pki_->path() / "intruder";
    fs::create_directories(intruder);
    const fs::path real = pki_->path() / "pki/identities/observer";
    const fs::path rogue = pki_->path() / "rogue/identities/observer";
    for (const char* f : {"identity_ca.pem", "cert.pem", "key.pem"})
      fs::copy_file(real / f, intruder / f);
    for (const char* f : {"permissions_ca.pem", "governance.p7s", "permissions.p7s"})
      fs::copy_file(rogue / f, intruder / f);
    // CVE-2023-24011: Cyclone 0.10.2 verifies a signed document against the
    // signer certificate it carries, chained to the permissions CA. The
    // self-signer signs a command grant with its own identity key; with one CA
    // for both, that would chain. lauvsim-pki keeps two (docs/security.md).
    const fs::path self = pki_->path() / "self-signer";
    fs::create_directories(self);
    for (const char* f : {"identity_ca.pem", "cert.pem", "key.pem"})
      fs::copy_file(real / f, self / f);
    fs::copy_file(real / "identity_ca.pem", self / "permissions_ca.pem");
    const std::string sign = "openssl smime -sign -text -signer " + (real / "cert.pem").string() +
                             " -inkey " + (real / "key.pem").string();
    ASSERT_EQ(shell(sign + " -in " + dir + "/pki/governance.xml -out " +
                    (self / "governance.p7s").string()),
              0);
    ASSERT_EQ(shell(sign + " -in " + (rogue / "permissions.xml").string() + " -out " +
                    (self / "permissions.p7s").string()),
              0);
  }
  static void TearDownTestSuite() {
    delete pki_;
    pki_ = nullptr;
  }
  static fs::path identity(const std::string& name) {
    return name == "intruder" || name == "self-signer" ? pki_->path() / name
                                                       : pki_->path() / "pki/identities" / name;
  }
  static dds::DomainConfig secured(std::uint32_t domain, const std::string& name) {
    dds::DomainConfig d = test_domain(domain);
    d.security = dds::security_files_in(identity(name));
    return d;
  }

  /// lauvsimd in fast mode at speed 1, DDS on `domain`, with the daemon's identity.
  std::unique_ptr<DaemonProcess> start_daemon(int domain, double duration = 0) {
    std::string text =
        set_key(with_dds(set_key(default_config_text(), "mode:", "fast"), domain), "speed:", "1.0");
    if (duration > 0)
      text = set_key(text, "duration:", std::to_string(duration));
    LaunchOptions o;
    o.args = {"--config",       dir_.write("lauvsimd.yaml", text).string(),
              "--security",     identity("daemon").string(),
              "--json-summary", (dir_ / "lauvsimd.json").string()};
    return std::make_unique<DaemonProcess>(dir_.path(), o);
  }
  nlohmann::json daemon_summary() const {
    return nlohmann::json::parse(read_text(dir_ / "lauvsimd.json"), nullptr, false);
  }

  /// Writes a thrust command at 10 Hz for `d` (as a controller would).
  static void command_thrust(dds::Writer<lauv_msg_ThrusterCommand>& w, std::chrono::seconds d) {
    lauv_msg_ThrusterCommand c{};
    std::strncpy(c.header.vehicle, "lauv_1", sizeof c.header.vehicle - 1);
    c.command = 0.8;
    for (auto end = std::chrono::steady_clock::now() + d; std::chrono::steady_clock::now() < end;) {
      w.write(c);
      std::this_thread::sleep_for(100ms);
    }
  }

  /// The daemon applied no command: the thruster's feedback at rest all along.
  static void expect_thruster_at_rest(const Collector<lauv_msg_ThrusterState>& state) {
    for (const auto& s : state.samples())
      ASSERT_EQ(s.command, 0.0) << "the thruster moved at sim time " << s.header.sim_time_ns;
  }

  /// A participant with `identity` commands the thruster for 4 s: the daemon,
  /// which checks a remote writer's permissions itself, never matches it.
  void expect_the_daemon_refuses(int domain, const std::string& identity) {
    auto daemon = start_daemon(domain);
    ASSERT_TRUE(daemon->wait_for_log("ready:", 30s)) << daemon->err();
    dds::Participant other(secured(domain, identity));
    Collector<lauv_msg_ThrusterState> state(other, "lauv_1/thruster/state");
    dds::Writer<lauv_msg_ThrusterCommand> cmd(other, "lauv_1/thruster/command",
                                              dds::StreamKind::kCommand);
    command_thrust(cmd, 4s);
    EXPECT_EQ(cmd.matched(), 0u);
    EXPECT_EQ(state.size(), 0u);
    stop_and_expect_exit_0(*daemon);
    EXPECT_EQ(daemon_summary()["dds"]["commands_accepted"], 0);
    EXPECT_EQ(daemon_summary()["vehicles"][0]["rpm"].get<double>(), 0.0);
  }

  static TestDir* pki_;
  TestDir dir_;
};

TestDir* DdsSecurity::pki_ = nullptr;

// openssl, not our code, judges what lauvsim-pki made: the chain of each
// certificate and the S/MIME signature of each signed document.
TEST_F(DdsSecurity, OpensslVerifiesTheCertificatesAndTheSignedDocuments) {
  const std::string pki = (pki_->path() / "pki").string();
  for (const char* name : {"daemon", "controller", "shore"}) {
    const std::string id = identity(name).string();
    EXPECT_EQ(shell("openssl verify -CAfile " + pki + "/ca/identity_ca.pem " + id +
                    "/cert.pem >/dev/null"),
              0)
        << name;
    for (const char* doc : {"governance.p7s", "permissions.p7s"})
      EXPECT_EQ(shell("openssl smime -verify -in " + id + "/" + doc + " -CAfile " + pki +
                      "/ca/permissions_ca.pem -out /dev/null 2>/dev/null"),
                0)
          << name << " " << doc;
    // A private key only its owner reads.
    EXPECT_EQ(fs::status(identity(name) / "key.pem").permissions() & fs::perms::group_all,
              fs::perms::none);
  }
  // The intruder's permissions do not verify against the real permissions CA.
  EXPECT_NE(shell("openssl smime -verify -in " + identity("intruder").string() +
                  "/permissions.p7s -CAfile " + pki +
                  "/ca/permissions_ca.pem -out /dev/null 2>/dev/null"),
            0);
}

TEST_F(DdsSecurity, ThePkiToolRefusesWhatItCannotDo) {
  const std::string pki = (pki_->path() / "pki").string();
  EXPECT_EQ(shell(kPki + " init " + pki + " 2>/dev/null"), 64) << "a PKI is made once";
  EXPECT_EQ(shell(kPki + " issue " + pki + " x --role admiral 2>/dev/null"), 64);
  EXPECT_EQ(shell(kPki + " issue " + pki + " 'a b' --role observer 2>/dev/null"), 64);
  EXPECT_EQ(shell(kPki + " init " + (dir_ / "p").string() + " --domains 0-232 2>/dev/null"), 64)
      << "Cyclone's governance parser refuses domain ids above 230";
}

TEST_F(DdsSecurity, AParticipantWithoutAnIdentityNeitherDiscoversTheDaemonNorMovesItsThruster) {
  constexpr int kDomain = 202;
  auto daemon = start_daemon(kDomain);
  ASSERT_TRUE(daemon->wait_for_log("ready:", 30s)) << daemon->err();
  dds::Participant plain(test_domain(kDomain));
  Collector<lauv_msg_Imu> imu(plain, "lauv_1/imu");
  dds::Writer<lauv_msg_ThrusterCommand> cmd(plain, "lauv_1/thruster/command",
                                            dds::StreamKind::kCommand);
  // What the plain participant learns of the daemon's endpoints, from DDS's
  // own discovery data: nothing.
  const dds_entity_t publications =
      dds_create_reader(plain.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  ASSERT_GT(publications, 0);
  command_thrust(cmd, 4s);
  dds_instance_handle_t self = 0;
  ASSERT_EQ(dds_get_instance_handle(plain.handle(), &self), DDS_RETCODE_OK);
  std::vector<std::string> seen;  // other participants' publications
  void* samples[64] = {};
  dds_sample_info_t infos[64];
  const int n = dds_take(publications, samples, infos, 64, 64);
  for (int i = 0; i < n; ++i) {
    const auto* e = static_cast<dds_builtintopic_endpoint_t*>(samples[i]);
    if (infos[i].valid_data && e->participant_instance_handle != self)
      seen.push_back(e->topic_name);
  }
  if (n > 0)
    dds_return_loan(publications, samples, n);
  for (const std::string& t : seen)
    EXPECT_NE(t.rfind("lauv_1/", 0), 0u) << "discovered the daemon's " << t;
  EXPECT_EQ(imu.size(), 0u);
  EXPECT_EQ(imu.matched(), 0u);
  EXPECT_EQ(cmd.matched(), 0u);
  stop_and_expect_exit_0(*daemon);
  const auto s = daemon_summary();
  ASSERT_TRUE(s.is_object());
  EXPECT_GT(s["dds"]["samples_written"].get<int>(), 100) << "the daemon published meanwhile";
  EXPECT_EQ(s["dds"]["commands_accepted"], 0);
  EXPECT_EQ(s["vehicles"][0]["rpm"].get<double>(), 0.0);
}

TEST_F(DdsSecurity, AnIdentityWithoutTheCommandGrantReadsTheSensorsButCannotWriteCommands) {
  constexpr int kDomain = 203;
  auto daemon = start_daemon(kDomain);
  dds::Participant observer(secured(kDomain, "observer"));
  Collector<lauv_msg_Imu> imu(observer, "lauv_1/imu");
  ASSERT_TRUE(eventually([&] { return imu.size() > 10; }, 30s))
      << "an authenticated reader with the grant reads\n"
      << daemon->err();
  try {
    dds::Writer<lauv_msg_ThrusterCommand> cmd(observer, "lauv_1/thruster/command",
                                              dds::StreamKind::kCommand);
    ADD_FAILURE() << "the observer could create a command writer";
  } catch (const dds::DdsError& e) {
    EXPECT_EQ(e.retcode(), DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) << e.what();
  }
  stop_and_expect_exit_0(*daemon);
  EXPECT_EQ(daemon_summary()["dds"]["commands_accepted"], 0);
}

// A participant whose own (rogue) permissions CA signed it a command grant.
TEST_F(DdsSecurity, PermissionsSignedByAnotherCaMoveNothing) {
  expect_the_daemon_refuses(204, "intruder");
}

// CVE-2023-24011 does not open the daemon: permissions its holder signed
// with its own identity key (which Cyclone 0.10.2 itself accepts locally
// when the permissions CA is the identity CA) do not chain to the daemon's
// permissions CA, which signs documents and never certificates.
TEST_F(DdsSecurity, PermissionsItsHolderSignedMoveNothing) {
  expect_the_daemon_refuses(208, "self-signer");
}

// The controller identity flies the default mission in lock-step, and the
// run is the same bits as without security.
TEST_F(DdsSecurity, TheControllerFliesTheMissionWithTheSameStateHashAsWithoutSecurity) {
  auto fly = [&](int domain, bool secure, const std::string& tag) {
    LaunchOptions d;
    d.name = "lauvsimd-" + tag;
    d.args = {"--config",
              dir_.write(tag + ".yaml",
                         with_dds(set_key(default_config_text(), "mode:", "lockstep"), domain))
                  .string()};
    LaunchOptions a;
    a.exe = AUTOPILOT_EXE;
    a.name = "autopilot-" + tag;
    a.args = {"--domain", std::to_string(domain), "--lockstep", "--mission",
              LAUV_SOURCE_DIR "/config/missions/dive-turn-surface.yaml"};
    if (secure) {
      // Recording reads the daemon's own streams: its grant covers them.
      d.args.insert(d.args.end(), {"--security", identity("daemon").string(), "--record",
                                   (dir_ / (tag + ".mcap")).string()});
      a.args.insert(a.args.end(), {"--security", identity("controller").string()});
    }
    DaemonProcess daemon(dir_.path(), d);
    DaemonProcess controller(dir_.path(), a);
    const auto c = controller.wait(180s);
    EXPECT_TRUE(c && c->exited && c->code == 0) << controller.err();
    const auto s = daemon.wait(60s);
    EXPECT_TRUE(s && s->exited && s->code == 0) << daemon.err();
    EXPECT_EQ(controller.out().find("failsafe"), std::string::npos) << controller.out();
    return state_hash_of(daemon.out());
  };
  const std::string secured_hash = fly(205, true, "secured");
  const std::string plain_hash = fly(205, false, "plain");
  ASSERT_FALSE(secured_hash.empty());
  EXPECT_EQ(secured_hash, plain_hash);
}

TEST_F(DdsSecurity, TheShoreConsoleAbortsThroughTheBridgeAndMayWriteNothingElse) {
  constexpr int kVehicle = 206, kShore = 207;
  auto daemon = start_daemon(kVehicle);
  auto bridge = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore,
                             {"--security", identity("bridge").string()});
  LaunchOptions o;
  o.exe = CONSOLE_EXE;
  o.name = "console";
  o.args = {"--domain", std::to_string(kShore), "--abort",
            "lauv_1",   "--security",           identity("shore").string()};
  DaemonProcess console(dir_.path(), o);
  const auto st = console.wait(60s);
  ASSERT_TRUE(st && st->exited && st->code == 0) << console.err() << bridge->err();
  EXPECT_TRUE(daemon->wait_for_log("ABORT received", 10s)) << daemon->err();
  {
    // The shore identity, on the shore domain: the abort is its one writer.
    dds::Participant shore(secured(kShore, "shore"));
    for (const char* topic : {"lauv_1/thruster/command", "lauv_1/fins/command"}) {
      EXPECT_THROW(dds::Writer<lauv_msg_ThrusterCommand>(shore, topic, dds::StreamKind::kCommand),
                   dds::DdsError)
          << topic;
    }
    EXPECT_THROW(dds::Writer<lauv_msg_Imu>(shore, "lauv_1/imu", dds::StreamKind::kSensor),
                 dds::DdsError);
    EXPECT_NO_THROW(dds::Writer<lauv_msg_Abort>(shore, "lauv_1/abort", dds::StreamKind::kLatched));
  }
  bridge->signal(SIGTERM);
  EXPECT_TRUE(bridge->wait(20s));
  stop_and_expect_exit_0(*daemon);
}

// A file missing from the six, or one that is not there, is named before any
// DDS is started.
TEST_F(DdsSecurity, AnIncompleteOrMissingIdentityIsNamed) {
  dds::SecurityFiles s = dds::security_files_in(identity("daemon"));
  EXPECT_EQ(dds::security_problem(s), "");
  s.permissions.clear();
  EXPECT_NE(dds::security_problem(s).find("permissions is not given"), std::string::npos);
  s = dds::security_files_in(dir_.path());
  EXPECT_NE(dds::security_problem(s).find("cannot read the identity_ca"), std::string::npos);

  const RunResult bad_dir =
      run_lauvsimd(dir_.path(), {"--config", dir_.write("c.yaml", default_config_text()).string(),
                                 "--security", (dir_ / "nowhere").string(), "--check-config"});
  EXPECT_EQ(bad_dir.status.code, 66) << bad_dir.err;
  EXPECT_NE(bad_dir.err.find("--security"), std::string::npos) << bad_dir.err;

  // In the file: every key but one; the error names the file, the line and the key.
  std::string text = with_dds(default_config_text(), 209);
  const fs::path id = identity("daemon");
  std::string block = "\n  security:";
  for (const auto& [key, file] :
       std::vector<std::pair<std::string, std::string>>{{"identity_ca", "identity_ca.pem"},
                                                        {"certificate", "cert.pem"},
                                                        {"private_key", "key.pem"},
                                                        {"permissions_ca", "permissions_ca.pem"},
                                                        {"governance", "governance.p7s"}})
    block += "\n    " + key + ": " + (id / file).string();
  text = replace_once(text, "  enabled: true", "  enabled: true" + block);
  const RunResult partial = run_lauvsimd(
      dir_.path(), {"--config", dir_.write("partial.yaml", text).string(), "--check-config"});
  EXPECT_EQ(partial.status.code, 78) << partial.err;
  EXPECT_NE(partial.err.find("dds.security"), std::string::npos) << partial.err;
  EXPECT_NE(partial.err.find("permissions is not given"), std::string::npos) << partial.err;
}

}  // namespace
}  // namespace lauv
