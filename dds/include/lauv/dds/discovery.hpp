// Who else is on the domain, from DDS's own discovery data (the builtin
// DCPSPublication and DCPSParticipant topics): the writers other
// participants have of a set of topics, and what each participant says it
// is. Every lauvsim participant puts "<program> pid <pid> on <host>" in its
// USER_DATA (domain.hpp), so a second simulator is named, not just numbered.
#pragma once

#include <dds/dds.h>

#include <set>
#include <string>
#include <vector>

#include "lauv/dds/domain.hpp"
#include "lauv/dds/endpoint.hpp"

namespace lauv::dds {

/// The USER_DATA a lauvsim participant carries: "<program> pid <pid> on <host>".
std::string participant_description();

/// What the participant with GUID `key` says it is (its USER_DATA), or
/// "participant <GUID>" when it says nothing or is not (yet) discovered.
std::string describe_participant(const Participant& p, const dds_guid_t& key);

/// What the participant of `writer`, a writer matched with `reader`, says it is.
std::string describe_matched_writer(const Participant& p, dds_entity_t reader,
                                    dds_instance_handle_t writer);

/// Another participant writing one of the watched topics.
struct RemoteWriter {
  std::string topic;        // the first of the watched topics it was seen writing
  std::string participant;  // describe_participant()
};

/// The other participants that write any of `topics`, as discovery reports
/// them. Not thread-safe: one thread polls it.
class PublicationWatch {
 public:
  /// Throws DdsError.
  PublicationWatch(const Participant& p, std::vector<std::string> topics);

  /// The participants other than this one seen writing a watched topic for
  /// the first time since the last call: each participant once, ever.
  std::vector<RemoteWriter> poll();
  /// Every other participant seen writing a watched topic so far.
  std::size_t participants_seen() const noexcept { return participants_.size(); }

 private:
  const Participant& participant_;
  std::set<std::string> topics_;
  Entity reader_;
  dds_instance_handle_t self_ = 0;
  std::set<std::string> participants_;  // GUIDs as text, each reported once
};

}  // namespace lauv::dds
