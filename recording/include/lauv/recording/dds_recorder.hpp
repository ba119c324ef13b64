// Records DDS topics to an MCAP file (mcap_writer.hpp) from its own thread:
// one reader per topic, every sample taken as its serialized CDR bytes
// (dds_takecdr, 4-byte encapsulation header included, as MCAP "cdr" and ROS 2
// expect), the IDL of its type as the channel's schema ("omgidl").
//
// It never slows the publishers down: its readers are best-effort and
// volatile, which matches every writer kind of dds/qos.hpp (a best-effort
// reader matches reliable writers, a volatile one transient-local writers) and
// never makes a reliable writer wait for it; their history is keep-all, so a
// sample that reaches the reader is not dropped while the thread is busy.
// The open chunk is flushed at least every flush_period, so a kill of the
// process loses at most that much of the recording.
//
// A sample's log_time is the wall clock (CLOCK_REALTIME, ns) when the recorder
// took it; its publish_time the DDS source timestamp; its sequence counts the
// channel's messages from 1. Not for the real-time loop (it allocates).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "lauv/dds/domain.hpp"
#include "lauv/dds/endpoint.hpp"
#include "lauv/dds/serialized_reader.hpp"
#include "lauv/dds/topics.hpp"
#include "lauv/recording/mcap_writer.hpp"

namespace lauv::recording {

/// One topic to record: its full DDS name ("lauv_1/imu", "lauvsim/clock") and
/// its catalogue entry (type, kind).
struct RecordedTopic {
  std::string name;
  const dds::TopicSpec* spec = nullptr;
};

/// Every topic of `catalogue` (the daemon passes the topic catalogue,
/// drivers/topic_catalogue.hpp): the per-vehicle ones for each of
/// `vehicles`, the daemon-wide ones once ("record everything" for --record).
std::vector<RecordedTopic> catalogue_topics(std::span<const dds::TopicSpec> catalogue,
                                            std::span<const std::string> vehicles);

/// The MCAP profile of the project's recordings (lauvsimd --record and
/// lauvsim record): what record-info and the fit commands expect.
inline constexpr const char* kLauvsimProfile = "lauvsim";

struct DdsRecorderOptions {
  /// The open chunk is written and fflush()ed at least this often.
  std::chrono::nanoseconds flush_period = std::chrono::seconds(1);
  /// Chunk size threshold and fdatasync (see McapWriterOptions).
  McapWriterOptions writer{};
  /// MCAP Header fields.
  std::string profile = "";
  std::string library = "";  // "": "lauvsim <version>"
};

/// Per topic: samples written to the file.
struct RecordedCount {
  std::string topic;
  std::uint64_t messages = 0;
};

class DdsRecorder {
 public:
  /// Creates the file (its Schema and Channel records), one reader per topic
  /// under `participant` (which must outlive the recorder), and starts the
  /// thread. Throws McapError (the file), DdsError (a reader), or
  /// std::invalid_argument (a null spec, a duplicate topic name).
  DdsRecorder(const dds::Participant& participant, std::span<const RecordedTopic> topics,
              const std::filesystem::path& path, const DdsRecorderOptions& options = {});
  /// stop().
  ~DdsRecorder();
  DdsRecorder(const DdsRecorder&) = delete;
  DdsRecorder& operator=(const DdsRecorder&) = delete;

  /// Takes what the readers still hold, writes the summary and closes the
  /// file; joins the thread. Idempotent. False if anything failed to be
  /// written (see error()).
  bool stop();

  /// Any thread, at any time.
  std::vector<RecordedCount> counts() const;
  std::uint64_t recorded(std::string_view topic) const;  // 0 for a topic not recorded
  std::uint64_t total_recorded() const noexcept;
  /// Samples taken but not written (disk full, I/O error) plus failed takes.
  std::uint64_t write_failures() const noexcept { return failures_.load(); }
  /// Chunks written so far.
  std::uint64_t chunks() const noexcept { return chunks_.load(); }
  bool failed() const noexcept { return failures_.load() > 0; }
  /// The first write error, with the file name ("" if none).
  std::string error() const;
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  struct Slot {
    std::string topic;
    dds::SerializedReader reader;
    std::uint16_t channel = 0;
    std::uint32_t sequence = 0;
    std::atomic<std::uint64_t> recorded{0};
  };

  void run();
  void drain();
  void note_error();

  std::filesystem::path path_;
  DdsRecorderOptions options_;
  McapWriter writer_;  // used by the thread only (and by stop() after the join)
  std::vector<std::unique_ptr<Slot>> slots_;
  dds::WaitSet waitset_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> failures_{0};
  std::atomic<std::uint64_t> chunks_{0};
  std::uint64_t take_failures_ = 0;  // thread only
  mutable std::mutex error_mutex_;
  std::string error_;
  bool stopped_ = false;
  bool stop_ok_ = true;
  std::thread thread_;
};

}  // namespace lauv::recording
