#include "lauv/fit/recorded_streams.hpp"

#include <map>

#include "lauv/fit/cdr_reader.hpp"

namespace lauv::fit {

const TopicStream* RecordedStreams::find(std::string_view topic) const noexcept {
  for (const TopicStream& t : topics)
    if (t.topic == topic)
      return &t;
  return nullptr;
}

RecordedStreams decode_streams(const recording::McapReadResult& recording) {
  RecordedStreams s;
  std::map<std::uint16_t, std::size_t> by_channel;
  std::uint16_t clock_channel = 0;
  bool has_clock = false;
  for (const recording::McapChannelInfo& c : recording.channels) {
    if (c.topic == kClockTopic) {
      clock_channel = c.id;
      has_clock = true;
    }
    TopicStream t;
    t.topic = c.topic;
    const recording::McapSchemaInfo* schema = recording.schema(c.schema_id);
    t.type = schema != nullptr ? schema->name : "";
    by_channel[c.id] = s.topics.size();
    s.topics.push_back(std::move(t));
  }
  for (const recording::McapMessageInfo& m : recording.messages) {
    const auto it = by_channel.find(m.channel_id);
    if (it == by_channel.end())
      continue;  // the reader keeps only messages of known channels; defensive
    TopicStream& t = s.topics[it->second];
    try {
      if (has_clock && m.channel_id == clock_channel) {
        RecordedClock c = decode_clock(m.data);
        t.headers.push_back(c.header);
        s.clocks.push_back(std::move(c));
      } else {
        t.headers.push_back(decode_header(m.data));
      }
    } catch (const CdrError& e) {
      t.errors.add(e.what());
      if (has_clock && m.channel_id == clock_channel)
        s.clock_errors.add(e.what());
    }
  }
  return s;
}

std::vector<RecordedImu> decode_imu_topic(const recording::McapReadResult& recording,
                                          std::string_view topic, DecodeErrors& errors) {
  std::vector<RecordedImu> out;
  const recording::McapChannelInfo* channel = nullptr;
  for (const recording::McapChannelInfo& c : recording.channels)
    if (c.topic == topic)
      channel = &c;
  if (channel == nullptr)
    return out;
  for (const recording::McapMessageInfo& m : recording.messages) {
    if (m.channel_id != channel->id)
      continue;
    try {
      out.push_back(decode_imu(m.data));
    } catch (const CdrError& e) {
      errors.add(e.what());
    }
  }
  return out;
}

}  // namespace lauv::fit
