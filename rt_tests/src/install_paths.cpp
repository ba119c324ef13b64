#include "lauv/rt_tests/install_paths.hpp"

#include <unistd.h>

namespace lauv::rt_tests {

std::string config_dir() {
  const std::string built = LAUV_SOURCE_DIR "/config";
  return ::access((built + "/lauvsimd.yaml").c_str(), F_OK) == 0 ? built
                                                                 : LAUV_INSTALLED_CONFIG_DIR;
}

std::string lauvsimd_path() {
  return ::access(LAUVSIMD_PATH, X_OK) == 0 ? LAUVSIMD_PATH : LAUV_INSTALLED_LAUVSIMD;
}

}  // namespace lauv::rt_tests
