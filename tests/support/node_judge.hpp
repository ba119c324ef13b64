// The tests' node.js judges (the .mjs files beside them) and where their npm
// packages are: build/npm of the source tree, where scripts/install-deps puts
// them, or the folder LAUV_NPM_DIR in the environment names.
#pragma once

#include <cstdlib>
#include <string>

#include "run_command.hpp"  // the judges are run with it

namespace lauv::test_support {

inline std::string npm_dir() {
  const char* env = std::getenv("LAUV_NPM_DIR");
  return env != nullptr && *env != '\0' ? env : LAUV_SOURCE_DIR "/build/npm";
}

}  // namespace lauv::test_support
