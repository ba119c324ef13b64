// The console's view model and text, without DDS or a terminal: staleness by
// each stream's own rhythm, where samples go, and what the text says,
// an abort's status among it.
#include <gtest/gtest.h>

#include <cstring>

#include "abort_status.hpp"
#include "vehicle_view.hpp"
#include "view_text.hpp"

namespace lauv::console {
namespace {

using namespace std::chrono_literals;

const Clock::time_point t0 = Clock::time_point{} + 1000s;

template <class T>
T named(const char* vehicle, double sim_s) {
  T m{};
  std::strncpy(m.header.vehicle, vehicle, sizeof m.header.vehicle - 1);
  m.header.sim_time_ns = static_cast<std::int64_t>(sim_s * 1e9);
  return m;
}

TEST(Latest, LearnsTheIntervalOfItsArrivals) {
  Latest<lauv_msg_DepthSensor> l;
  EXPECT_FALSE(l.has());
  for (int i = 0; i < 5; ++i)
    l.update(lauv_msg_DepthSensor{}, t0 + i * 1s);
  EXPECT_EQ(l.count, 5u);
  EXPECT_NEAR(l.mean_interval_s, 1.0, 1e-9);
  l.update(lauv_msg_DepthSensor{}, t0 + 6s);  // a 2 s gap: 0.75·1 + 0.25·2
  EXPECT_NEAR(l.mean_interval_s, 1.25, 1e-9);
}

TEST(Staleness, ByTheStreamsOwnIntervalWithAFloorAndAFirstSampleLimit) {
  const StalePolicy p;  // factor 3, min 1 s, first 5 s
  EXPECT_FALSE(is_stale(0, 0.0, 100.0, p)) << "no data is not stale";
  EXPECT_FALSE(is_stale(1, 0.0, 4.9, p));
  EXPECT_TRUE(is_stale(1, 0.0, 5.1, p));
  EXPECT_FALSE(is_stale(10, 1.0, 2.9, p)) << "1 Hz: stale after 3 s";
  EXPECT_TRUE(is_stale(10, 1.0, 3.1, p));
  EXPECT_FALSE(is_stale(10, 0.1, 0.9, p)) << "10 Hz: 0.3 s is under the 1 s floor";
  EXPECT_TRUE(is_stale(10, 0.1, 1.1, p));
}

// Two beacons replying in turn every 2 s: each beacon's range is 4 s apart,
// which must not read as stale, but silence of the whole stream does.
TEST(Staleness, LblBeaconsInTurnAreFreshUntilTheStreamStops) {
  VehicleView v;
  for (int i = 0; i < 6; ++i) {
    auto m = named<lauv_msg_LblRange>("lauv_1", 2.0 * i);
    m.beacon_id = 1 + i % 2;
    m.valid = true;
    v.apply(m, t0 + i * 2s);
  }  // beacon 1 at 0, 4, 8 s; beacon 2 at 2, 6, 10 s
  const StalePolicy p;
  EXPECT_FALSE(v.lbl_stale(1, t0 + 11s, p)) << "3 s old, replies every 4 s";
  EXPECT_FALSE(v.lbl_stale(2, t0 + 11s, p));
  EXPECT_EQ(v.stale_streams(t0 + 11s, p), "");
  // Nothing for 7 s > 3 × 2 s: the stream and so every beacon are stale.
  EXPECT_TRUE(v.lbl_stale(1, t0 + 17s, p));
  EXPECT_TRUE(v.lbl_stale(2, t0 + 17s, p));
  EXPECT_EQ(v.stale_streams(t0 + 17s, p), "lbl1,lbl2");
}

TEST(ViewSet, TelemetryGoesToTheVehicleItNamesOrToAllWhenUnnamed) {
  ViewSet views;
  views.vehicle("lauv_1");
  views.vehicle("lauv_2");
  auto m = named<lauv_msg_DaemonTelemetry>("lauv_2", 1.0);
  m.cpu_load_pct = 2.5;
  views.apply_telemetry(m, t0);
  EXPECT_FALSE(views.find("lauv_1")->telemetry.has());
  EXPECT_DOUBLE_EQ(views.find("lauv_2")->telemetry.msg.cpu_load_pct, 2.5);

  auto unnamed = named<lauv_msg_DaemonTelemetry>("", 2.0);  // read on a daemon's domain
  unnamed.cpu_load_pct = 7.0;
  views.apply_telemetry(unnamed, t0 + 1s);
  EXPECT_DOUBLE_EQ(views.find("lauv_1")->telemetry.msg.cpu_load_pct, 7.0);
  EXPECT_DOUBLE_EQ(views.find("lauv_2")->telemetry.msg.cpu_load_pct, 7.0);

  // A name the console does not follow (never discovered, refused, or not a
  // vehicle name at all) adds no vehicle and changes none: it is counted.
  for (const char* other : {"lauv_9", "bad-name"}) {
    auto stray = named<lauv_msg_DaemonTelemetry>(other, 3.0);
    stray.cpu_load_pct = 99.0;
    views.apply_telemetry(stray, t0 + 2s);
  }
  EXPECT_EQ(views.size(), 2u);
  EXPECT_EQ(views.telemetry_unmatched(), 2u);
  EXPECT_DOUBLE_EQ(views.find("lauv_1")->telemetry.msg.cpu_load_pct, 7.0);
}

TEST(VehicleView, RefusesMoreBeaconIdsThanAnLblNetworkHas) {
  VehicleView v;
  for (std::uint32_t id = 0; id < 40; ++id) {
    auto m = named<lauv_msg_LblRange>("lauv_1", 1.0);
    m.beacon_id = 1000 + id;
    v.apply(m, t0);
  }
  EXPECT_EQ(v.lbl.size(), VehicleView::kMaxBeacons);
  EXPECT_EQ(v.beacons_refused, 40u - VehicleView::kMaxBeacons);
  auto known = named<lauv_msg_LblRange>("lauv_1", 2.0);
  known.beacon_id = 1000;  // a beacon already shown still updates
  v.apply(known, t0 + 1s);
  EXPECT_EQ(v.lbl[1000].count, 2u);
}

TEST(VehicleView, SimTimeIsTheNewestOfItsStreams) {
  VehicleView v;
  EXPECT_DOUBLE_EQ(v.sim_time_s(), -1.0);
  v.apply(named<lauv_msg_GroundTruth>("lauv_1", 12.5), t0);
  v.apply(named<lauv_msg_DepthSensor>("lauv_1", 12.0), t0);
  EXPECT_DOUBLE_EQ(v.sim_time_s(), 12.5);
}

// The panel line for each subject: values with their units, "no data" before
// the first sample, and STALE with the age once the stream has stopped.
TEST(DetailLines, ShowValuesNoDataAndStale) {
  VehicleView v;
  v.name = "lauv_1";
  const StalePolicy p;
  auto find = [](const std::vector<TextLine>& lines, const std::string& label) {
    for (const TextLine& l : lines)
      if (l.text.rfind(label, 0) == 0)
        return l;
    return TextLine{"(missing " + label + ")", false};
  };
  EXPECT_EQ(find(detail_lines(v, t0, p), "Depth").text, "Depth      no data");

  auto d = named<lauv_msg_DepthSensor>("lauv_1", 12.3);
  d.depth = 5.02137;
  d.pressure = 151650.0;
  v.apply(d, t0);
  auto t = named<lauv_msg_GroundTruth>("lauv_1", 12.3);
  t.attitude[2] = -90.0 * 3.14159265358979323846 / 180.0;  // heading 270
  t.velocity[0] = 0.3;
  t.velocity[1] = 0.4;  // |(0.3, 0.4, 0)| = 0.5 m/s
  v.apply(t, t0);

  const auto lines = detail_lines(v, t0 + 500ms, p);
  const TextLine depth = find(lines, "Depth");
  EXPECT_NE(depth.text.find("5.021 m (sensor)"), std::string::npos) << depth.text;
  EXPECT_NE(depth.text.find("t 12.30 s, 0.5 s ago"), std::string::npos) << depth.text;
  EXPECT_FALSE(depth.stale);
  EXPECT_NE(find(lines, "Attitude").text.find("heading 270.0 deg"), std::string::npos);
  EXPECT_NE(find(lines, "Speed").text.find("0.50 m/s"), std::string::npos);
  EXPECT_EQ(find(lines, "GPS").text, "GPS        no data");

  const TextLine old = find(detail_lines(v, t0 + 6s, p), "Depth");  // one sample: 5 s limit
  EXPECT_TRUE(old.stale);
  EXPECT_NE(old.text.find("STALE 6.0 s"), std::string::npos) << old.text;
}

TEST(DetailLines, TheCtdShowsTemperatureSalinityAndItsStaleness) {
  VehicleView v;
  v.name = "lauv_1";
  const StalePolicy p;
  auto ctd_line = [](const std::vector<TextLine>& lines) {
    for (const TextLine& l : lines)
      if (l.text.rfind("CTD", 0) == 0)
        return l;
    return TextLine{"(no CTD line)", false};
  };
  EXPECT_EQ(ctd_line(detail_lines(v, t0, p)).text, "CTD        no data");
  auto c = named<lauv_msg_Ctd>("lauv_1", 3.0);
  c.temperature = 14.25;
  c.salinity = 35.712;
  c.conductivity = 4.2101;
  c.sound_speed = 1503.4;
  v.apply(c, t0);
  const TextLine line = ctd_line(detail_lines(v, t0 + 100ms, p));
  EXPECT_NE(line.text.find("14.250 °C"), std::string::npos) << line.text;
  EXPECT_NE(line.text.find("salinity 35.712"), std::string::npos) << line.text;
  EXPECT_NE(line.text.find("sound 1503.4 m/s"), std::string::npos) << line.text;
  EXPECT_FALSE(line.stale);
  EXPECT_NE(update_line(v, t0 + 100ms, p).find(" temp=14.250 sal=35.712 "), std::string::npos);
  EXPECT_TRUE(ctd_line(detail_lines(v, t0 + 6s, p)).stale);
  EXPECT_EQ(v.stale_streams(t0 + 6s, p), "ctd");
}

TEST(UpdateLine, KeyValuesWithDashForNeverReceivedAndTheStaleStreams) {
  VehicleView v;
  v.name = "lauv_1";
  const StalePolicy p;
  auto d = named<lauv_msg_DepthSensor>("lauv_1", 4.0);
  d.depth = 2.5;
  v.apply(d, t0);
  auto th = named<lauv_msg_ThrusterState>("lauv_1", 4.2);
  th.mode = lauv_msg_ACTUATOR_ABORTED;
  th.rpm = 12.0;
  v.apply(th, t0 + 4s);

  const std::string fresh = update_line(v, t0 + 4s, p);
  EXPECT_EQ(fresh.rfind("vehicle=lauv_1 t=4.20 ", 0), 0u) << fresh;
  EXPECT_NE(fresh.find(" depth=2.500 depth_t=4.00 "), std::string::npos) << fresh;
  EXPECT_NE(fresh.find(" n=- "), std::string::npos) << "no truth yet: " << fresh;
  EXPECT_NE(fresh.find(" thruster=ABORTED rpm=12 "), std::string::npos) << fresh;
  EXPECT_NE(fresh.find(" gps=- "), std::string::npos) << fresh;
  EXPECT_NE(fresh.find(" stale=none"), std::string::npos) << fresh;

  const std::string later = update_line(v, t0 + 6s, p);  // depth 6 s old (limit 5)
  EXPECT_NE(later.find(" stale=depth"), std::string::npos) << later;
}

TEST(ListRow, NamesTheModeAndTheStaleStreams) {
  VehicleView v;
  v.name = "lauv_7";
  EXPECT_NE(list_row(v, t0, StalePolicy{}).find("no data"), std::string::npos);
  auto th = named<lauv_msg_ThrusterState>("lauv_7", 1.0);
  th.mode = lauv_msg_ACTUATOR_FAILSAFE;
  v.apply(th, t0);
  const std::string row = list_row(v, t0 + 10s, StalePolicy{});
  EXPECT_NE(row.find("FAILSAFE"), std::string::npos) << row;
  EXPECT_NE(row.find("STALE: thruster"), std::string::npos) << row;
}

// An abort's status says who carries it, not a bare count: no reader is "no
// bridge" only once matching had time; a matched reader with a quiet vehicle
// is not a bridge that is surely there (a killed one stays matched until its
// lease ends).
TEST(AbortLink, SaysNoBridgeOnlyAfterTheMatchWaitAndDoubtsAQuietReader) {
  AbortStatus s;
  s.state = AbortState::kSent;
  s.sent = t0;
  auto has = [](const std::string& text, const char* part) {
    return text.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(abort_link_text(s, t0 + 1s), "looking for a bridge"));
  EXPECT_FALSE(has(abort_link_text(s, t0 + 1s), "NO BRIDGE"));
  EXPECT_TRUE(has(abort_link_text(s, t0 + kMatchWait), "NO BRIDGE: no reader"));

  s.matched = 1;
  s.ever_matched = true;
  EXPECT_TRUE(has(abort_link_text(s, t0 + 1s), "1 reader(s) matched, nothing heard"));
  EXPECT_FALSE(abort_link_quiet(s, t0 + 1s));
  EXPECT_TRUE(abort_link_quiet(s, t0 + kQuietAfter)) << "never heard since it was sent";

  s.heard = t0 + 2s;
  EXPECT_TRUE(has(abort_link_text(s, t0 + 2500ms), "vehicle heard 0.5 s ago"));
  EXPECT_FALSE(abort_link_quiet(s, t0 + 2s + kQuietAfter - 1ms));
  const std::string quiet = abort_link_text(s, t0 + 8s);
  EXPECT_TRUE(abort_link_quiet(s, t0 + 8s));
  EXPECT_TRUE(has(quiet, "nothing heard from the vehicle for 6.0 s")) << quiet;
  EXPECT_TRUE(has(quiet, "a killed bridge stays matched up to 10 s")) << quiet;

  s.matched = 0;  // its lease ended, or it left
  EXPECT_TRUE(has(abort_link_text(s, t0 + 1s), "NO BRIDGE any more"));
}

TEST(AbortLink, TheVehicleIsHeardByItsNewestSampleOfAnyStream) {
  VehicleView v;
  EXPECT_EQ(last_heard(v), Clock::time_point{});
  v.apply(named<lauv_msg_GroundTruth>("lauv_1", 1.0), t0);
  v.apply(named<lauv_msg_ThrusterState>("lauv_1", 1.0), t0 + 2s);
  v.apply(named<lauv_msg_DepthSensor>("lauv_1", 1.0), t0 + 1s);
  EXPECT_EQ(last_heard(v), t0 + 2s);
}

}  // namespace
}  // namespace lauv::console
