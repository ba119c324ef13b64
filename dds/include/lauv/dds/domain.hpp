// The DDS domain and participant of one process. Every lauvsim process pins
// Cyclone DDS to the configuration it is given: by default the loopback
// interface, no multicast, unicast discovery to 127.0.0.1 (design.md), so that
// nothing leaves the machine. A Cyclone XML profile (config/cyclonedds/) can
// replace the default, for the shore link for example.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lauv/dds/security.hpp"

namespace lauv::dds {

/// lauvsim's default DDS domain (the daemon's and its tools'): not 0, which
/// every other DDS application on a machine shares by default.
inline constexpr std::uint32_t kDefaultDomain = 73;

/// The largest domain id Cyclone's default port mapping can give ports for:
/// 7400 + 250 × id + 11 + 2 × participant index must stay below 65536.
inline constexpr std::uint32_t kMaxDomainId = 232;

/// "" if `id` is a domain id Cyclone can use, else why not ("is out of range ...").
std::string domain_id_problem(std::uint64_t id);

struct DomainConfig {
  std::uint32_t domain_id = kDefaultDomain;
  /// Cyclone XML profile file; empty: the built-in loopback profile below.
  std::filesystem::path profile;
  // Built-in profile:
  std::string interface = "lo";
  std::vector<std::string> peers{"127.0.0.1"};
  int max_participants = 32;  // discovery probes participant indices 0..this on each peer
  /// How long deleting a reliable writer waits for acknowledgements it still
  /// lacks (Cyclone's Internal/WriterLingerDuration, 1 s if unset), on top of
  /// the built-in profile or the file. The wait is per writer and one after
  /// the other, and a reader whose process was killed stays matched until its
  /// lease ends (10 s): with Cyclone's 1 s, a process with several reliable
  /// writers then takes seconds to exit.
  std::optional<std::chrono::milliseconds> writer_linger;
  /// DDS Security for this participant (security.hpp); none named: off.
  SecurityFiles security;
};

/// The Cyclone XML of the built-in profile (or the profile file's content),
/// followed by a fragment with `writer_linger` if it is set and one with the
/// security files if any (Cyclone reads a comma-separated list of XML
/// fragments; a later one wins).
/// Throws std::runtime_error if the profile file cannot be read.
std::string cyclone_config_xml(const DomainConfig& config);

/// A domain configured explicitly (dds_create_domain) and one participant in
/// it. Move-only; deleting it deletes every entity created under it.
class Participant {
 public:
  /// Throws DdsError (e.g. the domain id is out of range, the domain already
  /// exists with another configuration in this process, the interface does
  /// not exist, or a security file is missing or refused by Cyclone).
  explicit Participant(const DomainConfig& config);
  ~Participant();
  Participant(Participant&& o) noexcept;
  Participant& operator=(Participant&&) = delete;
  Participant(const Participant&) = delete;

  dds_entity_t handle() const noexcept { return participant_; }
  std::uint32_t domain_id() const noexcept { return domain_id_; }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  std::uint32_t domain_id_ = 0;
};

}  // namespace lauv::dds
