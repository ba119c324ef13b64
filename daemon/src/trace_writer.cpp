#include "lauv/daemon/trace_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace lauv::daemon {

TraceWriter::TraceWriter(const std::filesystem::path& path, std::vector<std::string> vehicle_names)
    : path_(path.string()), names_(std::move(vehicle_names)) {
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) {
    throw std::runtime_error("cannot write the trace file '" + path_ +
                             "': " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  std::fputs(
      "sim_time_s,tick,vehicle,x,y,z,phi,theta,psi,u,v,w,p,q,r,rpm,fin0,fin1,fin2,fin3,"
      "thruster_cmd\n",
      file_);
}

TraceWriter::~TraceWriter() {
  if (file_)
    std::fclose(file_);
}

void TraceWriter::write(const TruthSample& s) {
  const std::string& name = s.vehicle >= 0 && static_cast<std::size_t>(s.vehicle) < names_.size()
                                ? names_[s.vehicle]
                                : "?";
  std::fprintf(file_, "%lld.%09lld,%lld,%s", static_cast<long long>(s.sim_time_ns / 1'000'000'000),
               static_cast<long long>(s.sim_time_ns % 1'000'000'000),
               static_cast<long long>(s.tick), name.c_str());
  for (double v : s.eta)
    std::fprintf(file_, ",%.17g", v);
  for (double v : s.nu)
    std::fprintf(file_, ",%.17g", v);
  std::fprintf(file_, ",%.17g", s.rpm);
  for (double v : s.fins)
    std::fprintf(file_, ",%.17g", v);
  if (std::fprintf(file_, ",%.17g\n", s.thruster_command) < 0 || std::ferror(file_)) {
    ++failed_rows_;  // e.g. a full disk: counted and reported, never hidden
    return;
  }
  ++rows_;
}

void TraceWriter::flush() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) {
    throw std::runtime_error("error writing the trace file '" + path_ +
                             "': " + std::strerror(errno));
  }
}

}  // namespace lauv::daemon
