#include "lauv/dds/discovery.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>  // program_invocation_short_name
#include <cstdio>
#include <iterator>

#include "lauv/dds/dds_error.hpp"

namespace lauv::dds {

namespace {

std::string guid_text(const dds_guid_t& g) {
  std::string s;
  char b[3];
  for (unsigned char c : g.v) {
    std::snprintf(b, sizeof b, "%02x", c);
    s += b;
  }
  return s;
}

}  // namespace

std::string participant_description() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0)
    host[0] = '\0';
  return std::string(program_invocation_short_name) + " pid " + std::to_string(getpid()) + " on " +
         (host[0] != '\0' ? host : "?");
}

std::string describe_participant(const Participant& p, const dds_guid_t& key) {
  Entity reader(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr));
  std::string said;
  if (reader) {
    void* samples[64] = {};
    dds_sample_info_t infos[64];
    const int n = dds_read(reader.handle(), samples, infos, 64, 64);
    for (int i = 0; i < n; ++i) {
      const auto* s = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      void* data = nullptr;
      size_t size = 0;
      if (infos[i].valid_data && std::equal(std::begin(key.v), std::end(key.v), s->key.v) &&
          dds_qget_userdata(s->qos, &data, &size) && size > 0)
        said.assign(static_cast<const char*>(data), size);
      dds_free(data);
    }
    if (n > 0)
      dds_return_loan(reader.handle(), samples, n);
  }
  return said.empty() ? "participant " + guid_text(key)
                      : said + " (participant " + guid_text(key) + ")";
}

std::string describe_matched_writer(const Participant& p, dds_entity_t reader,
                                    dds_instance_handle_t writer) {
  dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader, writer);
  if (e == nullptr)
    return "a writer that has gone";
  const std::string said = describe_participant(p, e->participant_key);
  dds_builtintopic_free_endpoint(e);
  return said;
}

PublicationWatch::PublicationWatch(const Participant& p, std::vector<std::string> topics)
    : participant_(p), topics_(topics.begin(), topics.end()) {
  reader_ = Entity(
      check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
            "create a reader of DDS's discovered publications"));
  check(dds_get_instance_handle(p.handle(), &self_), "read this participant's instance handle");
}

std::vector<RemoteWriter> PublicationWatch::poll() {
  std::vector<RemoteWriter> found;
  for (;;) {
    void* samples[32] = {};
    dds_sample_info_t infos[32];
    const int n = dds_take(reader_.handle(), samples, infos, 32, 32);
    if (n <= 0)
      break;
    for (int i = 0; i < n; ++i) {
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      // A new writer arrives as a valid sample in state ALIVE; a gone one as
      // a dispose (not valid data), which needs no report.
      if (!infos[i].valid_data || e->participant_instance_handle == self_ ||
          topics_.count(e->topic_name) == 0)
        continue;
      if (participants_.insert(guid_text(e->participant_key)).second)
        found.push_back({e->topic_name, describe_participant(participant_, e->participant_key)});
    }
    dds_return_loan(reader_.handle(), samples, n);
  }
  return found;
}

}  // namespace lauv::dds
