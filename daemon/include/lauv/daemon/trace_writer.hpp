// The ground-truth trajectory (--trace FILE.csv): one line per vehicle per
// tick, every value printed with 17 significant digits so it reads back to the
// same bits. Written by the output thread, never by the loop.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lauv/daemon/simulation.hpp"

namespace lauv::daemon {

class TraceWriter {
 public:
  /// Opens (truncates) the file and writes the header. Throws std::runtime_error.
  TraceWriter(const std::filesystem::path& path, std::vector<std::string> vehicle_names);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void write(const TruthSample& s);
  /// Flushes to the kernel; throws std::runtime_error on a write error.
  void flush();
  std::int64_t rows() const { return rows_; }  // rows written without an error
  std::int64_t failed_rows() const { return failed_rows_; }

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<std::string> names_;
  std::int64_t rows_ = 0;
  std::int64_t failed_rows_ = 0;
};

}  // namespace lauv::daemon
