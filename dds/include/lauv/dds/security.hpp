// DDS Security (OMG DDS Security 1.1) for one participant: the six files of
// its identity and permissions, handed to Cyclone DDS's builtin plugins
// (authentication, access control, cryptography). With them, a participant
// talks only to participants whose certificates the same identity CA signed,
// and writes and reads only the topics its signed permissions grant.
// scripts/lauvsim-pki makes them for development; docs/security.md says how a
// deployment keeps them.
#pragma once

#include <filesystem>
#include <string>

namespace lauv::dds {

struct SecurityFiles {
  std::filesystem::path identity_ca;     // PEM: the CA that signs every participant's certificate
  std::filesystem::path certificate;     // PEM: this participant's certificate
  std::filesystem::path private_key;     // PEM: its private key (mode 0600)
  std::filesystem::path permissions_ca;  // PEM: the CA that signs governance and permissions
  std::filesystem::path governance;      // S/MIME: the domain's rules (what is protected how)
  std::filesystem::path permissions;     // S/MIME: what this participant may publish and subscribe

  /// Security is on when any file is named (security_problem() then wants all six).
  bool enabled() const;
};

/// The files of an identity directory as scripts/lauvsim-pki issues it
/// (identity_ca.pem, cert.pem, key.pem, permissions_ca.pem, governance.p7s,
/// permissions.p7s); no check that they exist.
SecurityFiles security_files_in(const std::filesystem::path& directory);

/// "" if `files` is off or usable, else what is wrong: a file missing from the
/// six, one that cannot be read, a name Cyclone's configuration would expand
/// ('$'), or Cyclone's security plugins not installed.
std::string security_problem(const SecurityFiles& files);

/// Where Cyclone DDS's builtin security plugins are (Debian's libddsc0debian
/// puts them outside the library path, so they are loaded by full name).
std::filesystem::path security_plugin_directory();

/// The Cyclone XML fragment (",<CycloneDDS>...") that turns security on for
/// every participant of the domain; "" when `files` is off. Relative names are
/// made absolute against the current directory.
std::string security_xml(const SecurityFiles& files);

/// The configuration keys (dds.security in the daemon's file, each side's
/// security in the bridge's), for ConfigReader and the key tables.
template <class A>
void serialize(A& a, SecurityFiles& s) {
  a.field("identity_ca", s.identity_ca,
          {.must_exist = true,
           .what = "identity CA certificate",
           .doc = "PEM; signs every participant's certificate"});
  a.field(
      "certificate", s.certificate,
      {.must_exist = true, .what = "identity certificate", .doc = "PEM; this process's identity"});
  a.field("private_key", s.private_key,
          {.must_exist = true, .what = "private key", .doc = "PEM; readable by this process only"});
  a.field("permissions_ca", s.permissions_ca,
          {.must_exist = true,
           .what = "permissions CA certificate",
           .doc = "PEM; signs the governance and the permissions"});
  a.field("governance", s.governance,
          {.must_exist = true,
           .what = "governance document",
           .doc = "S/MIME signed: what is protected, how"});
  a.field("permissions", s.permissions,
          {.must_exist = true,
           .what = "permissions document",
           .doc = "S/MIME signed: the topics this identity may publish and subscribe"});
  a.rule("identity_ca", [&](const auto&) { return security_problem(s); });
}

}  // namespace lauv::dds
