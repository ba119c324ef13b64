// A recording's samples as the fits see them: per channel (topic) the
// decoded header of every message, in the order recorded, and the sim clock.
// A message that does not decode is counted with the first error and left
// out; the rest of its topic is kept.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lauv/fit/recorded_messages.hpp"
#include "lauv/recording/mcap_reader.hpp"

namespace lauv::fit {

/// The sim clock's topic (drivers/topic_catalogue.hpp, topic::kClock).
inline constexpr std::string_view kClockTopic = "lauvsim/clock";

struct DecodeErrors {
  std::uint64_t count = 0;
  std::string first;  // the first error's message
  void add(const std::string& what) {
    if (count++ == 0)
      first = what;
  }
};

struct TopicStream {
  std::string topic, type;  // the channel's topic and its schema's name
  std::vector<RecordedHeader> headers;
  DecodeErrors errors;
};

struct RecordedStreams {
  std::vector<TopicStream> topics;    // every channel, in the file's channel order
  std::vector<RecordedClock> clocks;  // the clock topic's samples, in the order recorded
  DecodeErrors clock_errors;

  const TopicStream* find(std::string_view topic) const noexcept;
};

/// The headers of every message of `recording` (read with keep_messages).
RecordedStreams decode_streams(const recording::McapReadResult& recording);

/// The Imu samples of `topic`, in the order recorded; a message that does
/// not decode is counted in `errors`.
std::vector<RecordedImu> decode_imu_topic(const recording::McapReadResult& recording,
                                          std::string_view topic, DecodeErrors& errors);

}  // namespace lauv::fit
