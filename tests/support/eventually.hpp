// Polls a condition until it holds or a generous timeout passes. The timeout
// is only there so that a broken loop fails instead of hanging; no test
// depends on how fast the condition becomes true.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

namespace lauv::test_support {

/// `poll`: the pause between checks; longer for a condition that is costly
/// to check (one that runs a program, say).
inline bool eventually(const std::function<bool()>& done,
                       std::chrono::milliseconds timeout = std::chrono::seconds(60),
                       std::chrono::milliseconds poll = std::chrono::milliseconds(1)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline)
      return false;
    std::this_thread::sleep_for(poll);
  }
  return true;
}

}  // namespace lauv::test_support
