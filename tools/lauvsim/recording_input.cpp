#include "recording_input.hpp"

#include <iostream>

namespace lauv::tools {

recording::McapReadResult read_recording_for_fit(const std::string& command,
                                                 const std::string& path) {
  recording::McapReadResult r = recording::read_mcap(path);
  if (r.status != recording::McapStatus::kClosed)
    std::cerr << "lauvsim " << command << ": warning: '" << path << "' is "
              << recording::to_string(r.status) << " (" << r.reason << "): using its valid part, "
              << r.message_count << " messages in " << r.valid_chunks << " chunks (bytes 0.."
              << r.valid_bytes << " of " << r.file_size << ")\n";
  return r;
}

std::string topic_file_stem(const std::string& topic) {
  std::string s = topic;
  for (char& c : s)
    if (c == '/')
      c = '_';
  return s;
}

}  // namespace lauv::tools
