// Errors of the Cyclone DDS C API, as exceptions with the call that failed and
// Cyclone's own text. Only set-up code throws; the data path (write, take)
// reports through return values so that a vanished peer never unwinds a thread.
#pragma once

#include <stdexcept>
#include <string>

namespace lauv::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what_failed, int retcode);
  int retcode() const noexcept { return retcode_; }

 private:
  int retcode_;
};

/// Throws DdsError if `ret` is negative (a Cyclone return code or entity); returns it otherwise.
int check(int ret, const char* what_failed);

}  // namespace lauv::dds
