#include "lauv/dds/domain.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lauv/dds/dds_error.hpp"
#include "lauv/dds/discovery.hpp"

namespace lauv::dds {

namespace {

std::string linger_fragment(const DomainConfig& c) {
  if (!c.writer_linger)
    return {};
  return ",<CycloneDDS><Domain id=\"any\"><Internal><WriterLingerDuration>" +
         std::to_string(c.writer_linger->count()) +
         "ms</WriterLingerDuration></Internal></Domain></CycloneDDS>";
}

}  // namespace

std::string cyclone_config_xml(const DomainConfig& c) {
  if (!c.profile.empty()) {
    std::ifstream f(c.profile);
    if (!f)
      throw std::runtime_error("cannot read the Cyclone DDS profile '" + c.profile.string() + "'");
    std::ostringstream s;
    s << f.rdbuf() << linger_fragment(c) << security_xml(c.security);
    return s.str();
  }
  std::ostringstream x;
  // Loopback only, no multicast: unicast discovery to the listed peers, each
  // probed on the ports of participant indices 0..max_participants.
  x << "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\""
    << c.interface << "\"/></Interfaces><AllowMulticast>false</AllowMulticast></General>"
    << "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>"
    << c.max_participants << "</MaxAutoParticipantIndex><Peers>";
  for (const std::string& p : c.peers)
    x << "<Peer address=\"" << p << "\"/>";
  x << "</Peers></Discovery><Tracing><Verbosity>none</Verbosity></Tracing></Domain></CycloneDDS>"
    << linger_fragment(c) << security_xml(c.security);
  return x.str();
}

std::string domain_id_problem(std::uint64_t id) {
  if (id <= kMaxDomainId)
    return "";
  return "is out of range 0.." + std::to_string(kMaxDomainId) +
         " (Cyclone's default port mapping, 7400 + 250 x domain id, has no ports above it)";
}

Participant::Participant(const DomainConfig& config) : domain_id_(config.domain_id) {
  if (const std::string problem = domain_id_problem(config.domain_id); !problem.empty())
    throw DdsError("use domain " + std::to_string(config.domain_id) + ", which " + problem,
                   DDS_RETCODE_BAD_PARAMETER);
  if (const std::string problem = security_problem(config.security); !problem.empty())
    throw DdsError("use the DDS Security files: " + problem, DDS_RETCODE_BAD_PARAMETER);
  const std::string xml = cyclone_config_xml(config);
  domain_ = dds_create_domain(config.domain_id, xml.c_str());
  if (domain_ < 0 && domain_ != DDS_RETCODE_PRECONDITION_NOT_MET)
    check(domain_, ("create DDS domain " + std::to_string(config.domain_id)).c_str());
  // PRECONDITION_NOT_MET: this process already created the domain (another
  // participant of it); the new participant joins that one.
  if (domain_ < 0)
    domain_ = 0;
  // Who this is, for the others' discovery data (discovery.hpp): a second
  // simulator on the domain is then named, not just numbered.
  dds_qos_t* qos = dds_create_qos();
  const std::string description = participant_description();
  dds_qset_userdata(qos, description.data(), description.size());
  participant_ = dds_create_participant(config.domain_id, qos, nullptr);
  dds_delete_qos(qos);
  if (participant_ < 0) {
    const int rc = participant_;
    if (domain_ > 0)
      dds_delete(domain_);
    // With security, Cyclone refuses a participant whose certificate, key or
    // signed documents do not verify (its log says which, when tracing is on).
    const std::string what =
        "create a participant in DDS domain " + std::to_string(config.domain_id) +
        (config.security.enabled()
             ? " with DDS Security (certificate " + config.security.certificate.string() +
                   "; do the CAs, the key and the signed documents match?)"
             : "");
    check(rc, what.c_str());
  }
}

Participant::~Participant() {
  if (participant_ > 0)
    dds_delete(participant_);
  if (domain_ > 0)
    dds_delete(domain_);
}

Participant::Participant(Participant&& o) noexcept
    : domain_(o.domain_), participant_(o.participant_), domain_id_(o.domain_id_) {
  o.domain_ = 0;
  o.participant_ = 0;
}

}  // namespace lauv::dds
