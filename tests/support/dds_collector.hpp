// Test-side DDS: a participant on the test's own domain (loopback profile) and
// collectors that take every sample of a topic on a thread of their own, so
// an integration test can look at what lauvsimd published from another
// process.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "lauv/dds/endpoint.hpp"

namespace lauv::test_support {

inline dds::DomainConfig test_domain(std::uint32_t id) {
  dds::DomainConfig d;
  d.domain_id = id;
  return d;
}

template <class T>
class Collector {
 public:
  Collector(const dds::Participant& p, const std::string& topic,
            dds::StreamKind kind = dds::StreamKind::kSensor, dds::QosOptions qos = {})
      : reader_(p, topic, kind, qos), waitset_(p) {
    waitset_.attach(reader_.handle());
    thread_ = std::thread([this] {
      T buf[32];
      while (!stop_.load()) {
        waitset_.wait(std::chrono::milliseconds(20));
        for (int n; (n = reader_.take(buf)) > 0;) {
          std::lock_guard lock(mutex_);
          samples_.insert(samples_.end(), buf, buf + n);
        }
      }
    });
  }
  ~Collector() {
    stop_.store(true);
    waitset_.wake();
    thread_.join();
  }
  std::vector<T> samples() const {
    std::lock_guard lock(mutex_);
    return samples_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return samples_.size();
  }
  std::uint32_t matched() const { return reader_.matched(); }

 private:
  dds::Reader<T> reader_;
  dds::WaitSet waitset_;
  mutable std::mutex mutex_;
  std::vector<T> samples_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace lauv::test_support
