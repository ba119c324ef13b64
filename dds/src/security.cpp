#include "lauv/dds/security.hpp"

#include <array>
#include <fstream>
#include <sstream>
#include <utility>

namespace lauv::dds {

namespace {

using Path = std::filesystem::path;

/// The six files with the names errors use (the configuration's keys).
std::array<std::pair<const char*, const Path*>, 6> named(const SecurityFiles& s) {
  return {{{"identity_ca", &s.identity_ca},
           {"certificate", &s.certificate},
           {"private_key", &s.private_key},
           {"permissions_ca", &s.permissions_ca},
           {"governance", &s.governance},
           {"permissions", &s.permissions}}};
}

constexpr std::array<const char*, 3> kPlugins{"libdds_security_auth.so", "libdds_security_ac.so",
                                              "libdds_security_crypto.so"};

/// Escaped for XML text and attributes.
std::string xml_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string file_uri(const Path& p) {
  return "file:" + xml_text(std::filesystem::absolute(p).string());
}

std::string library(const char* file, const char* init, const char* finalize) {
  return "<Library path=\"" + xml_text((security_plugin_directory() / file).string()) +
         "\" initFunction=\"" + init + "\" finalizeFunction=\"" + finalize + "\"/>";
}

}  // namespace

bool SecurityFiles::enabled() const {
  for (const auto& [key, path] : named(*this))
    if (!path->empty())
      return true;
  return false;
}

SecurityFiles security_files_in(const Path& d) {
  return {d / "identity_ca.pem",    d / "cert.pem",       d / "key.pem",
          d / "permissions_ca.pem", d / "governance.p7s", d / "permissions.p7s"};
}

std::filesystem::path security_plugin_directory() {
  return LAUV_DDS_SECURITY_PLUGIN_DIR;
}

std::string security_problem(const SecurityFiles& s) {
  if (!s.enabled())
    return "";
  for (const auto& [key, path] : named(s)) {
    if (path->empty())
      return std::string("security needs all six files: ") + key + " is not given";
    if (path->string().find('$') != std::string::npos)
      return std::string(key) + " '" + path->string() +
             "' has a '$', which Cyclone's configuration would read as a variable";
    if (!std::ifstream(*path))
      return std::string("cannot read the ") + key + " '" + path->string() + "'";
  }
  for (const char* plugin : kPlugins) {
    std::error_code ec;
    const Path p = security_plugin_directory() / plugin;
    if (!std::filesystem::is_regular_file(p, ec))
      return "Cyclone DDS's security plugin '" + p.string() +
             "' is not installed (Debian's libddsc0debian ships it)";
  }
  return "";
}

std::string security_xml(const SecurityFiles& s) {
  if (!s.enabled())
    return "";
  std::ostringstream x;
  x << ",<CycloneDDS><Domain id=\"any\"><Security><Authentication>"
    << library(kPlugins[0], "init_authentication", "finalize_authentication") << "<IdentityCA>"
    << file_uri(s.identity_ca) << "</IdentityCA><IdentityCertificate>" << file_uri(s.certificate)
    << "</IdentityCertificate><PrivateKey>" << file_uri(s.private_key)
    << "</PrivateKey></Authentication><AccessControl>"
    << library(kPlugins[1], "init_access_control", "finalize_access_control") << "<PermissionsCA>"
    << file_uri(s.permissions_ca) << "</PermissionsCA><Governance>" << file_uri(s.governance)
    << "</Governance><Permissions>" << file_uri(s.permissions)
    << "</Permissions></AccessControl><Cryptographic>"
    << library(kPlugins[2], "init_crypto", "finalize_crypto")
    << "</Cryptographic></Security></Domain></CycloneDDS>";
  return x.str();
}

}  // namespace lauv::dds
