#include "lauv/dds/dds_error.hpp"

#include <dds/dds.h>

namespace lauv::dds {

DdsError::DdsError(const std::string& what_failed, int retcode)
    : std::runtime_error("DDS: cannot " + what_failed + ": " + dds_strretcode(retcode)),
      retcode_(retcode) {}

int check(int ret, const char* what_failed) {
  if (ret < 0)
    throw DdsError(what_failed, ret);
  return ret;
}

}  // namespace lauv::dds
