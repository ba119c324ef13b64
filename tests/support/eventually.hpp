// Polls a condition until it holds or a generous timeout passes. The timeout
// is only there so that a broken loop fails instead of hanging; no test
// depends on how fast the condition becomes true.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

namespace lauv::test_support {

inline bool eventually(const std::function<bool()>& done,
                       std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace lauv::test_support
