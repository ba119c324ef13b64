// Throughput of the recording path (figures, never pass/fail): the MCAP
// writer alone, and the whole recorder (Writer<T> -> DDS -> recorder thread ->
// file) on one process, in messages per second.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include "lauv/dds/endpoint.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/recording/dds_recorder.hpp"
#include "lauv/recording/mcap_writer.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_file(const char* name) {
  return fs::temp_directory_path() / (std::string(name) + "_" + std::to_string(getpid()) + ".mcap");
}

// One Imu-sized message (the CDR of lauv::msg::Imu is about 140 bytes).
void BM_McapWriterMessage(benchmark::State& state) {
  const fs::path path = temp_file("lauv_bench_writer");
  {
    lauv::recording::McapWriter w(path, "", "bench");
    const std::uint16_t s = w.add_schema("lauv::msg::Imu", "omgidl", "struct Imu {};");
    const std::uint16_t c = w.add_channel(s, "lauv_1/imu", "cdr");
    const std::vector<std::uint8_t> data(static_cast<std::size_t>(state.range(0)), 0x5A);
    std::uint32_t seq = 0;
    for (auto _ : state) {
      ++seq;
      benchmark::DoNotOptimize(w.write_message(c, seq, seq, seq, data));
    }
    w.close();
    state.SetItemsProcessed(state.iterations());
    state.SetBytesProcessed(state.iterations() * state.range(0));
  }
  fs::remove(path);
}
BENCHMARK(BM_McapWriterMessage)->Arg(140)->Arg(1024)->UseRealTime();

// Batches of 1000 Imu samples written by a reliable Writer, timed until the
// recorder thread has taken and written all of them.
void BM_DdsRecorderEndToEnd(benchmark::State& state) {
  lauv::dds::DomainConfig config;
  config.domain_id = 189;
  lauv::dds::Participant p(config);
  const fs::path path = temp_file("lauv_bench_recorder");
  const lauv::dds::TopicSpec* imu = lauv::drivers::find_topic(lauv::drivers::devices::Imu::name);
  std::vector<lauv::recording::RecordedTopic> topics{{"lauv_1/imu", imu}};
  {
    lauv::recording::DdsRecorder rec(p, topics, path);
    lauv::dds::Writer<lauv_msg_Imu> w(p, "lauv_1/imu", lauv::dds::StreamKind::kSensor,
                                      {.reliable_sensors = true});
    while (w.matched() == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    constexpr int kBatch = 1000;
    std::uint64_t target = 0;
    lauv_msg_Imu s{};
    for (auto _ : state) {
      for (int i = 0; i < kBatch; ++i) {
        s.heading = i;
        w.write(s);
      }
      target += kBatch;
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (rec.total_recorded() < target && std::chrono::steady_clock::now() < give_up)
        std::this_thread::yield();
      if (rec.total_recorded() < target) {
        state.SkipWithError("samples not recorded within 10 s");
        break;
      }
    }
    rec.stop();
    state.SetItemsProcessed(static_cast<std::int64_t>(target));
    state.counters["write_failures"] = static_cast<double>(rec.write_failures());
  }
  fs::remove(path);
}
BENCHMARK(BM_DdsRecorderEndToEnd)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
