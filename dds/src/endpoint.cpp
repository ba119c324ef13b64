#include "lauv/dds/endpoint.hpp"

#include <time.h>

namespace lauv::dds {

std::int64_t wall_time_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

Entity::~Entity() {
  if (e_ > 0)
    dds_delete(e_);
}

Entity& Entity::operator=(Entity&& o) noexcept {
  if (this != &o) {
    if (e_ > 0)
      dds_delete(e_);
    e_ = o.e_;
    o.e_ = 0;
  }
  return *this;
}

SampleWriter::SampleWriter(const Participant& p, const std::string& topic, const TopicSpec& spec,
                           const QosOptions& options)
    : topic_(check(dds_create_topic(p.handle(), spec.descriptor, topic.c_str(), nullptr, nullptr),
                   ("create topic " + topic).c_str())),
      name_(topic) {
  const Qos qos = make_qos(spec.kind, options);
  writer_ = Entity(check(dds_create_writer(p.handle(), topic_.handle(), qos.get(), nullptr),
                         ("create writer " + topic).c_str()));
}

ReaderEntities open_reader(const Participant& p, const std::string& topic, const TopicSpec& spec,
                           const QosOptions& options) {
  ReaderEntities e;
  e.topic =
      Entity(check(dds_create_topic(p.handle(), spec.descriptor, topic.c_str(), nullptr, nullptr),
                   ("create topic " + topic).c_str()));
  const Qos qos = make_qos(spec.kind, options);
  if (options.reader_depth > 0)
    dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, options.reader_depth);
  e.reader = Entity(check(dds_create_reader(p.handle(), e.topic.handle(), qos.get(), nullptr),
                          ("create reader " + topic).c_str()));
  return e;
}

SampleReader::SampleReader(const Participant& p, const std::string& topic, const TopicSpec& spec,
                           const QosOptions& options)
    : name_(topic) {
  ReaderEntities e = open_reader(p, topic, spec, options);
  topic_ = std::move(e.topic);
  reader_ = std::move(e.reader);
}

WaitSet::WaitSet(const Participant& p)
    : waitset_(check(dds_create_waitset(p.handle()), "create a waitset")),
      guard_(check(dds_create_guardcondition(p.handle()), "create a guard condition")) {
  check(dds_waitset_attach(waitset_.handle(), guard_.handle(), guard_.handle()),
        "attach the guard condition");
}

void WaitSet::attach(dds_entity_t reader) {
  check(dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS), "set a reader's status mask");
  check(dds_waitset_attach(waitset_.handle(), reader, reader), "attach a reader to the waitset");
}

int WaitSet::wait(platform::Duration timeout) noexcept {
  const int n = dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout.count());
  bool triggered = false;
  dds_read_guardcondition(guard_.handle(), &triggered);
  if (triggered)
    dds_set_guardcondition(guard_.handle(), false);
  return n;
}

void WaitSet::wake() noexcept {
  dds_set_guardcondition(guard_.handle(), true);
}

}  // namespace lauv::dds
