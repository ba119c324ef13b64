#include "lauv/recording/dds_recorder.hpp"

#include <dds/dds.h>

#include <map>
#include <set>
#include <stdexcept>

#include "lauv/dds/dds_error.hpp"
#include "lauv/idl/idl_schema.hpp"

namespace lauv::recording {

namespace {

const char* kind_name(dds::StreamKind k) {
  switch (k) {
    case dds::StreamKind::kSensor:
      return "sensor";
    case dds::StreamKind::kCommand:
      return "command";
    case dds::StreamKind::kLatched:
      return "latched";
    case dds::StreamKind::kProtocol:
      return "protocol";
    case dds::StreamKind::kEvent:
      return "event";
  }
  return "?";
}

std::string library_name(const std::string& configured) {
  return configured.empty() ? std::string("lauvsim ") + LAUV_VERSION : configured;
}

}  // namespace

std::vector<RecordedTopic> catalogue_topics(std::span<const dds::TopicSpec> catalogue,
                                            std::span<const std::string> vehicles) {
  std::vector<RecordedTopic> out;
  for (const dds::TopicSpec& spec : catalogue) {
    if (!spec.per_vehicle) {
      out.push_back({spec.name, &spec});
      continue;
    }
    for (const std::string& v : vehicles)
      out.push_back({dds::topic_name(spec, v), &spec});
  }
  return out;
}

DdsRecorder::DdsRecorder(const dds::Participant& participant, std::span<const RecordedTopic> topics,
                         const std::filesystem::path& path, const DdsRecorderOptions& options)
    : path_(path),
      options_(options),
      writer_(path, options.profile, library_name(options.library), options.writer),
      waitset_(participant) {
  std::set<std::string> names;
  std::map<std::string, std::uint16_t> schema_ids;  // one Schema per type
  // Keep-all: nothing a writer sends is lost to a full history (see the header).
  const dds::Qos qos = dds::make_observer_qos(0);
  for (const RecordedTopic& t : topics) {
    if (t.spec == nullptr)
      throw std::invalid_argument("recording: topic '" + t.name + "' has no catalogue entry");
    if (!names.insert(t.name).second)
      throw std::invalid_argument("recording: topic '" + t.name + "' listed twice");
    auto [it, fresh] = schema_ids.try_emplace(t.spec->idl_name, 0);
    if (fresh)
      it->second = writer_.add_schema(t.spec->idl_name, "omgidl", idl::schema_text());
    auto slot = std::make_unique<Slot>();
    slot->topic = t.name;
    slot->channel =
        writer_.add_channel(it->second, t.name, "cdr", {{"dds_qos", kind_name(t.spec->kind)}});
    slot->reader = dds::SerializedReader(participant, t.name, *t.spec, qos);
    waitset_.attach(slot->reader.handle());
    slots_.push_back(std::move(slot));
  }
  // Schemas and channels reach the file before any chunk, and before a kill.
  writer_.flush();
  note_error();
  thread_ = std::thread([this] { run(); });
}

DdsRecorder::~DdsRecorder() {
  stop();
}

void DdsRecorder::note_error() {
  failures_.store(writer_.write_failures() + take_failures_);
  chunks_.store(writer_.chunk_count());
  if (writer_.failed()) {
    std::lock_guard lock(error_mutex_);
    if (error_.empty())
      error_ = writer_.error();
  }
}

void DdsRecorder::drain() {
  for (const auto& slot : slots_) {
    const int n = slot->reader.take_each([&](std::span<const std::uint8_t> bytes,
                                             const dds_sample_info_t& info) {
      const std::int64_t now = dds::wall_time_ns();
      const auto publish = info.source_timestamp > 0 ? info.source_timestamp : 0;
      if (writer_.write_message(slot->channel, ++slot->sequence, static_cast<std::uint64_t>(now),
                                static_cast<std::uint64_t>(publish), bytes))
        slot->recorded.fetch_add(1, std::memory_order_relaxed);
    });
    if (n < 0)
      ++take_failures_;
  }
}

void DdsRecorder::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = options_.flush_period.count() > 0
                          ? options_.flush_period
                          : std::chrono::nanoseconds(std::chrono::seconds(1));
  auto next_flush = Clock::now() + period;
  while (!stop_requested_.load()) {
    const auto left = next_flush - Clock::now();
    const auto timeout = std::clamp<std::chrono::nanoseconds>(left, std::chrono::milliseconds(1),
                                                              std::chrono::milliseconds(200));
    waitset_.wait(timeout);
    drain();
    if (Clock::now() >= next_flush) {
      writer_.flush();
      next_flush = Clock::now() + period;
    }
    note_error();
  }
  drain();
}

bool DdsRecorder::stop() {
  if (stopped_)
    return stop_ok_;
  stopped_ = true;
  stop_requested_.store(true);
  waitset_.wake();
  if (thread_.joinable())
    thread_.join();
  stop_ok_ = writer_.close();
  note_error();
  stop_ok_ = stop_ok_ && failures_.load() == 0;
  for (auto& slot : slots_)
    slot->reader = dds::SerializedReader();
  return stop_ok_;
}

std::vector<RecordedCount> DdsRecorder::counts() const {
  std::vector<RecordedCount> out;
  out.reserve(slots_.size());
  for (const auto& slot : slots_)
    out.push_back({slot->topic, slot->recorded.load(std::memory_order_relaxed)});
  return out;
}

std::uint64_t DdsRecorder::recorded(std::string_view topic) const {
  for (const auto& slot : slots_)
    if (slot->topic == topic)
      return slot->recorded.load(std::memory_order_relaxed);
  return 0;
}

std::uint64_t DdsRecorder::total_recorded() const noexcept {
  std::uint64_t n = 0;
  for (const auto& slot : slots_)
    n += slot->recorded.load(std::memory_order_relaxed);
  return n;
}

std::string DdsRecorder::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

}  // namespace lauv::recording
