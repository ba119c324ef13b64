// The shape of every configuration reader's fuzz target: the reader takes the
// input as the text of its file and either accepts it or throws a
// ConfigFileError (file, line, key, problem). Any other exception would escape
// the programs' handlers, which catch that one; it is a finding.
#pragma once

#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace lauv::fuzz {

template <class Read>
int read_config(const std::uint8_t* data, std::size_t size, Read&& read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const model::ConfigFileError& e) {
    FUZZ_CHECK(e.what()[0] != '\0');
  }
  return 0;
}

}  // namespace lauv::fuzz
