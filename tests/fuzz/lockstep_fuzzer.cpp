// The daemon's side of the lock-step protocol (daemon/lockstep_coordinator.hpp)
// driven by a fuzzed sequence of events: acknowledgements (any controller
// name, vehicle and tick, registrations and departures among them), commands
// with any sequence number, time passing, advances. Whatever arrives, the
// awaited tick only moves forward, one tick per granted advance, never past
// an acknowledgement not yet received from every controller still there.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "lauv/daemon/lockstep_coordinator.hpp"

namespace {

// Reads the input a field at a time; zeros once it is used up.
class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : data_(d), size_(n) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::int64_t int64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v = (v << 8) | byte();
    return static_cast<std::int64_t>(v);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

const char* const kNames[] = {"autopilot", "second", "stranger", ""};
const char* const kVehicles[] = {"lauv_1", "lauv_2", "nobody"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lauv;
  using namespace std::chrono;
  Bytes in(data, size);
  daemon::LockstepCoordinator c({"autopilot", "second"}, milliseconds(500), seconds(5));
  // What the coordinator was told, per configured controller: gone, and the
  // last tick it acknowledged and had accepted.
  struct Seen {
    bool left = false;
    std::int64_t acked = -1;
  } seen[2];
  platform::MonotonicTime now{};
  c.start(now);
  std::int64_t awaited = c.awaited();
  for (int events = 0; !in.empty() && events < 4096; ++events) {
    switch (in.byte() % 5) {
      case 0: {
        lauv_msg_LockstepAck ack{};
        std::strncpy(ack.controller, kNames[in.byte() % 4], sizeof ack.controller - 1);
        std::strncpy(ack.header.vehicle, kVehicles[in.byte() % 3], sizeof ack.header.vehicle - 1);
        ack.tick = (in.byte() % 2) ? awaited + static_cast<std::int8_t>(in.byte()) : in.int64();
        ack.thruster_seq = static_cast<std::uint64_t>(in.byte());
        ack.fin_seq = static_cast<std::uint64_t>(in.byte());
        const daemon::AckResult r = c.on_ack(ack, now);
        const std::string name = ack.controller;
        for (int i = 0; i < 2; ++i) {
          if (name != kNames[i])
            continue;
          if (r == daemon::AckResult::kLeft)
            seen[i].left = true;
          if (r == daemon::AckResult::kAccepted)
            seen[i].acked = ack.tick;
        }
        if (ack.tick > awaited)
          FUZZ_CHECK(r == daemon::AckResult::kFromTheFuture ||
                     r == daemon::AckResult::kUnknownController);
        break;
      }
      case 1:
        c.on_command(kVehicles[in.byte() % 3], in.byte() % 2,
                     static_cast<std::uint64_t>(in.byte()));
        break;
      case 2:
        now += milliseconds(in.byte());
        break;
      case 3: {
        const bool advanced = c.try_advance(now);
        FUZZ_CHECK(c.awaited() == awaited + (advanced ? 1 : 0));
        if (advanced) {
          FUZZ_CHECK(!(seen[0].left && seen[1].left));
          for (const Seen& s : seen)
            FUZZ_CHECK(s.left || s.acked == awaited);
        }
        awaited = c.awaited();
        break;
      }
      case 4:
        (void)c.overdue(now);
        (void)c.missing();
        (void)c.all_left();
        break;
    }
    FUZZ_CHECK(c.awaited() == awaited);  // only try_advance moves it
  }
  return 0;
}
