#include "lauv/rt_tests/report_io.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace lauv::rt_tests {

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

bool write_json(const std::string& path, const nlohmann::json& report) {
  std::ofstream f(path);
  f << report.dump(2) << "\n";
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return false;
  }
  return true;
}

}  // namespace lauv::rt_tests
