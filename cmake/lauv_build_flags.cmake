# Flags every lauvsim target gets, through the interface target lauv::build_flags.
# -ffp-contract=off keeps floating point bit-reproducible (no fused multiply-add
# chosen by the compiler); -ffast-math is never used (design.md, determinism).
add_library(lauv_build_flags INTERFACE)
add_library(lauv::build_flags ALIAS lauv_build_flags)
target_compile_options(lauv_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow
  -ffp-contract=off -fno-fast-math
  $<$<BOOL:${LAUV_WERROR}>:-Werror>)

# Debian's hardening (dpkg-buildflags with hardening=+all; lintian checks the
# packaged programs for it): stack protector, fortified libc calls where the
# compiler optimises (glibc refuses _FORTIFY_SOURCE at -O0), full RELRO with
# immediate binding. PIE is GCC's default on Debian. Not in sanitizer builds,
# whose runtimes replace the fortified calls.
if(LAUV_SANITIZER STREQUAL "")
  target_compile_options(lauv_build_flags INTERFACE -fstack-protector-strong
    -fstack-clash-protection $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-D_FORTIFY_SOURCE=2>)
  target_link_options(lauv_build_flags INTERFACE LINKER:-z,relro LINKER:-z,now)
endif()

if(LAUV_SANITIZER STREQUAL "address")
  target_compile_options(lauv_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(lauv_build_flags INTERFACE -fsanitize=address,undefined)
elseif(LAUV_SANITIZER STREQUAL "thread")
  target_compile_options(lauv_build_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(lauv_build_flags INTERFACE -fsanitize=thread)
elseif(LAUV_SANITIZER STREQUAL "fuzzer")
  # libFuzzer's coverage instrumentation on every library, with ASan+UBSan;
  # only the fuzz targets link libFuzzer itself (tests/fuzz). Needs clang.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LAUV_SANITIZER=fuzzer needs clang (the fuzz preset sets it)")
  endif()
  target_compile_options(lauv_build_flags INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  target_link_options(lauv_build_flags INTERFACE -fsanitize=address,undefined)
elseif(NOT LAUV_SANITIZER STREQUAL "")
  message(FATAL_ERROR
    "LAUV_SANITIZER must be '', 'address', 'thread' or 'fuzzer', not '${LAUV_SANITIZER}'")
endif()
