// Counts heap allocations made by one thread, for lauvsim-rt-loop's check
// that the loop thread allocates nothing in steady state. Linking
// lauv_rt_alloc_counter replaces the global operator new/delete and (outside
// sanitizer builds) malloc/calloc/realloc through glibc's __libc_* entry
// points (posix_memalign and memalign are not wrapped: they allocate
// uncounted). An allocation counts when the allocating thread has called
// count_this_thread(true) and counting is enabled; the first counted one keeps
// its call stack so the report can say where it came from.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lauv::rt_tests::alloc {

/// Marks the calling thread as counted (or not).
void count_this_thread(bool counted) noexcept;
/// Global switch (e.g. on after the warm-up ticks).
void enable(bool on) noexcept;
std::uint64_t count() noexcept;
void reset() noexcept;
/// The symbolised stack of the first counted allocation since reset(); empty if none.
std::vector<std::string> first_backtrace();
/// True if malloc itself is counted (not only operator new).
bool counts_malloc() noexcept;

}  // namespace lauv::rt_tests::alloc
