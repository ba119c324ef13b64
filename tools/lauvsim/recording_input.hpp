// The recording a fit command reads: the whole file through the tolerant
// reader (recording/), a cut or corrupt one used up to its valid part with a
// warning on stderr naming how much is valid, a file that is not MCAP an
// error (McapError, exit 1).
#pragma once

#include <string>

#include "lauv/recording/mcap_reader.hpp"

namespace lauv::tools {

recording::McapReadResult read_recording_for_fit(const std::string& command,
                                                 const std::string& path);

/// "a/b" → "a_b": a topic as part of a file name.
std::string topic_file_stem(const std::string& topic);

}  // namespace lauv::tools
