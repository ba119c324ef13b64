# Cross build for aarch64 with Debian 12's cross toolchain (g++-aarch64-linux-gnu)
# and its arm64 libraries installed Multi-Arch beside the amd64 ones
# (scripts/install-deps-arm64, docs/arm64.md). Used by the "arm64" preset.
#
# No CMAKE_SYSROOT: Debian's cross compiler already searches the multiarch
# directories /usr/include/aarch64-linux-gnu and /usr/lib/aarch64-linux-gnu, and
# the architecture-independent headers in /usr/include serve both builds. ODE
# and yaml-cpp, which cannot be co-installed as arm64, come from the private
# sysroot that the install script unpacks into build/arm64-sysroot.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
# GCC notes on aarch64 that passing std::pair changed ABI in GCC 10.1: all of
# lauvsim and Debian 12's libraries are built by GCC 12, so it cannot bite.
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")

get_filename_component(LAUV_ARM64_SYSROOT "${CMAKE_CURRENT_LIST_DIR}/../build/arm64-sysroot" ABSOLUTE)
if(NOT EXISTS "${LAUV_ARM64_SYSROOT}/.packages")
  message(FATAL_ERROR "${LAUV_ARM64_SYSROOT} is missing: run scripts/install-deps-arm64 (or make test-arm64)")
endif()

# Config packages (yaml-cpp) from the private sysroot first, then the multiarch
# ones (/usr/lib/aarch64-linux-gnu/cmake, found through CMAKE_LIBRARY_ARCHITECTURE).
list(PREPEND CMAKE_PREFIX_PATH "${LAUV_ARM64_SYSROOT}/usr")

# pkg-config (ODE, libsystemd) must see only arm64 .pc files: the sysroot's,
# whose prefix the install script rewrote, then the multiarch ones.
set(ENV{PKG_CONFIG_LIBDIR}
    "${LAUV_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

# Programs run on the host (idlc from cyclonedds-tools: Cyclone's idlc_generate
# looks for it with find_program when cross compiling); libraries and headers
# never come from the amd64 directories.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)

# Test programs (gtest discovery and ctest) run through qemu-user. -L / makes
# qemu use the arm64 loader and libraries of libc6:arm64 and friends
# (/lib/ld-linux-aarch64.so.1, /usr/lib/aarch64-linux-gnu); the sysroot's ODE
# and yaml-cpp are found through the build tree's RPATH.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-aarch64;-L;/")
