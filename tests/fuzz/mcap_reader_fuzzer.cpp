// The MCAP reader (recording/mcap_reader.hpp), which `lauvsim record-info`
// and the tests point at recordings left by killed processes, on fuzzed
// files. It either throws McapError (no MCAP magic and Header) or reports
// how far the file is valid, consistently.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_check.hpp"
#include "lauv/recording/mcap_reader.hpp"

namespace {

// One in-memory file, rewritten for each input: read_mcap takes a path.
int file() {
  static const int fd = memfd_create("mcap_reader_fuzzer", 0);
  if (fd < 0)
    std::abort();
  return fd;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lauv::recording;
  const int fd = file();
  FUZZ_CHECK(ftruncate(fd, 0) == 0);
  FUZZ_CHECK(pwrite(fd, data, size, 0) == static_cast<ssize_t>(size));
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  McapReadResult r;
  try {
    r = read_mcap(path);
  } catch (const McapError&) {
    return 0;
  }
  FUZZ_CHECK(r.file_size == size);
  FUZZ_CHECK(r.valid_bytes <= r.file_size);
  FUZZ_CHECK(r.message_count == r.messages.size());
  FUZZ_CHECK((r.status == McapStatus::kClosed) == r.reason.empty());
  std::uint64_t per_channel = 0;
  for (const McapChannelInfo& c : r.channels)
    per_channel += c.message_count;
  FUZZ_CHECK(per_channel <= r.message_count);
  for (const McapMessageInfo& m : r.messages)
    FUZZ_CHECK(m.log_time >= r.first_log_time && m.log_time <= r.last_log_time);
  return 0;
}
