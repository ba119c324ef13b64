// Writers and readers over the Cyclone C API, typed (Writer<T>, Reader<T>)
// or by a TopicSpec for code that handles samples without knowing their type
// (SampleWriter, SampleReader). A writer stamps each sample's header with its
// sequence number and the wall-clock publication time (design.md), so every
// publisher does it the same way. The data path never throws: write() and
// take() report failure by their result, so a vanished peer costs a counted
// error, not a thread.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <span>
#include <string>

#include "lauv/dds/dds_error.hpp"
#include "lauv/dds/domain.hpp"
#include "lauv/dds/message_types.hpp"
#include "lauv/dds/qos.hpp"
#include "lauv/dds/topics.hpp"
#include "lauv/msg/header.h"

namespace lauv::dds {

/// CLOCK_REALTIME in ns since the epoch: the header's publication time.
std::int64_t wall_time_ns() noexcept;

/// Owns one Cyclone entity (deleted with it). Move-only.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e) noexcept : e_(e) {}
  ~Entity();
  Entity(Entity&& o) noexcept : e_(o.e_) { o.e_ = 0; }
  Entity& operator=(Entity&& o) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t handle() const noexcept { return e_; }
  explicit operator bool() const noexcept { return e_ > 0; }

 private:
  dds_entity_t e_ = 0;
};

/// A writer of the topic a TopicSpec describes, for code that holds its
/// samples as bytes (the daemon's publisher): the sample is the C struct of
/// the spec's type, which starts with its Header. write() stamps the
/// header's sequence number and wall-clock publication time (design.md), so
/// every publisher does it the same way.
class SampleWriter {
 public:
  SampleWriter() = default;
  /// Throws DdsError.
  SampleWriter(const Participant& p, const std::string& topic, const TopicSpec& spec,
               const QosOptions& options = {});

  /// `sample` points at a struct of the spec's type. Stamps header.seq and
  /// header.wall_time_ns, then writes. False on a DDS error (counted in errors()).
  bool write(void* sample) noexcept {
    auto* header = static_cast<lauv_msg_Header*>(sample);
    header->seq = ++seq_;
    header->wall_time_ns = wall_time_ns();
    if (dds_write(writer_.handle(), sample) < 0) {
      ++errors_;
      return false;
    }
    return true;
  }
  /// Readers currently matched (0: nobody listens, or the peer vanished).
  std::uint32_t matched() const noexcept {
    dds_publication_matched_status_t s{};
    return dds_get_publication_matched_status(writer_.handle(), &s) < 0 ? 0 : s.current_count;
  }
  std::uint64_t last_seq() const noexcept { return seq_; }
  std::uint64_t errors() const noexcept { return errors_; }
  const std::string& topic() const noexcept { return name_; }
  dds_entity_t handle() const noexcept { return writer_.handle(); }
  explicit operator bool() const noexcept { return static_cast<bool>(writer_); }

 private:
  Entity topic_;
  Entity writer_;
  std::string name_;
  std::uint64_t seq_ = 0;
  std::uint64_t errors_ = 0;
};

/// The writer of a topic of type T (a SampleWriter that takes only T).
template <class T>
class Writer {
 public:
  Writer() = default;
  /// Throws DdsError.
  Writer(const Participant& p, const std::string& topic, StreamKind kind,
         const QosOptions& options = {})
      : w_(p, topic, topic_spec<T>(topic.c_str(), kind, Direction::kDaemonPublishes, false),
           options) {}

  bool write(T& sample) noexcept { return w_.write(&sample); }
  std::uint32_t matched() const noexcept { return w_.matched(); }
  std::uint64_t last_seq() const noexcept { return w_.last_seq(); }
  std::uint64_t errors() const noexcept { return w_.errors(); }
  const std::string& topic() const noexcept { return w_.topic(); }
  dds_entity_t handle() const noexcept { return w_.handle(); }
  explicit operator bool() const noexcept { return static_cast<bool>(w_); }

 private:
  SampleWriter w_;
};

/// The topic and a reader of it, with the QoS of the spec's kind. Throws DdsError.
struct ReaderEntities {
  Entity topic, reader;
};
ReaderEntities open_reader(const Participant& p, const std::string& topic, const TopicSpec& spec,
                           const QosOptions& options);

template <class T>
class Reader {
 public:
  Reader() = default;
  /// Throws DdsError.
  Reader(const Participant& p, const std::string& topic, StreamKind kind,
         const QosOptions& options = {})
      : name_(topic) {
    ReaderEntities e = open_reader(
        p, topic, topic_spec<T>(topic.c_str(), kind, Direction::kDaemonSubscribes, false), options);
    topic_ = std::move(e.topic);
    reader_ = std::move(e.reader);
  }

  /// Takes up to out.size() valid samples into `out` (no allocation); returns
  /// how many, or a negative Cyclone return code.
  int take(std::span<T> out) noexcept {
    constexpr std::size_t kMax = 64;
    void* ptrs[kMax];
    dds_sample_info_t infos[kMax];
    const std::size_t n = out.size() < kMax ? out.size() : kMax;
    for (std::size_t i = 0; i < n; ++i)
      ptrs[i] = &out[i];
    const int got = dds_take(reader_.handle(), ptrs, infos, n, static_cast<uint32_t>(n));
    if (got <= 0)
      return got;
    int valid = 0;  // compact: drop the info-only samples (dispose, no writers)
    for (int i = 0; i < got; ++i) {
      if (!infos[i].valid_data || !from_followed_writer(infos[i].publication_handle))
        continue;
      if (valid != i)
        out[static_cast<std::size_t>(valid)] = out[static_cast<std::size_t>(i)];
      ++valid;
    }
    return valid;
  }
  /// One sample; false if none.
  bool take_one(T& out) noexcept { return take(std::span<T>(&out, 1)) == 1; }
  /// From now on take() keeps only the samples of the first writer it takes
  /// one from, and drops (and counts) any other writer's while that one is
  /// still matched: a second simulator's clock or streams never mix with the
  /// ones a controller started with, and a restarted bridge or daemon (the
  /// first writer gone) is followed again.
  void follow_first_writer() noexcept { follow_first_ = true; }
  /// Samples dropped because another writer sent them, and the first such
  /// writer (0: none; describe it with dds::describe_matched_writer).
  std::uint64_t foreign_samples() const noexcept { return foreign_; }
  dds_instance_handle_t foreign_writer() const noexcept { return foreign_writer_; }
  /// The first foreign writer, the first time it is asked for; 0 afterwards
  /// and while there is none: what a program says once.
  dds_instance_handle_t unreported_foreign_writer() noexcept {
    if (foreign_reported_ || foreign_writer_ == 0)
      return 0;
    foreign_reported_ = true;
    return foreign_writer_;
  }
  /// Writers currently matched.
  std::uint32_t matched() const noexcept {
    dds_subscription_matched_status_t s{};
    return dds_get_subscription_matched_status(reader_.handle(), &s) < 0 ? 0 : s.current_count;
  }
  const std::string& topic() const noexcept { return name_; }
  dds_entity_t handle() const noexcept { return reader_.handle(); }
  explicit operator bool() const noexcept { return static_cast<bool>(reader_); }

 private:
  bool from_followed_writer(dds_instance_handle_t writer) noexcept {
    if (!follow_first_)
      return true;
    if (followed_ == 0)
      followed_ = writer;
    if (writer == followed_)
      return true;
    if (!matched_writer(followed_)) {  // it left: follow the one that replaced it
      followed_ = writer;
      return true;
    }
    ++foreign_;
    if (foreign_writer_ == 0)
      foreign_writer_ = writer;
    return false;
  }

  bool matched_writer(dds_instance_handle_t writer) const noexcept {
    dds_instance_handle_t matched[16];
    const dds_return_t n = dds_get_matched_publications(reader_.handle(), matched, 16);
    for (dds_return_t i = 0; i < n && i < 16; ++i)
      if (matched[i] == writer)
        return true;
    return false;
  }

  Entity topic_;
  Entity reader_;
  std::string name_;
  bool follow_first_ = false, foreign_reported_ = false;
  dds_instance_handle_t followed_ = 0, foreign_writer_ = 0;
  std::uint64_t foreign_ = 0;
};

/// A reader of the topic a TopicSpec describes, for code that handles samples
/// without knowing their C type (measurement programs): each sample is seen
/// through its Header, which every lauvsim type starts with.
class SampleReader {
 public:
  SampleReader() = default;
  /// Throws DdsError.
  SampleReader(const Participant& p, const std::string& topic, const TopicSpec& spec,
               const QosOptions& options = {});

  /// Takes what the reader holds and calls f(header, sample) for each valid
  /// sample (loaned: valid during the call only). Returns how many, or a
  /// negative Cyclone return code.
  template <class F>
  int take_each(F&& f) noexcept {
    constexpr int kBatch = 32;
    int total = 0;
    for (;;) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const int n = dds_take(reader_.handle(), samples, infos, kBatch, kBatch);
      if (n < 0)
        return n;
      for (int i = 0; i < n; ++i) {
        if (!infos[i].valid_data)
          continue;
        f(*static_cast<const lauv_msg_Header*>(samples[i]), samples[i]);
        ++total;
      }
      if (n > 0)
        dds_return_loan(reader_.handle(), samples, n);
      if (n < kBatch)
        return total;
    }
  }
  dds_entity_t handle() const noexcept { return reader_.handle(); }
  const std::string& topic() const noexcept { return name_; }

 private:
  Entity topic_;
  Entity reader_;
  std::string name_;
};

/// Waits for data on any attached reader, or for wake() from another thread.
class WaitSet {
 public:
  explicit WaitSet(const Participant& p);  // throws DdsError
  /// Triggers when `reader` has data available. Throws DdsError.
  void attach(dds_entity_t reader);
  /// Returns the number of triggered entities (0 on timeout), negative on error.
  int wait(platform::Duration timeout) noexcept;
  /// Makes a current or the next wait() return at once. Any thread.
  void wake() noexcept;

 private:
  Entity waitset_;
  Entity guard_;
};

}  // namespace lauv::dds
