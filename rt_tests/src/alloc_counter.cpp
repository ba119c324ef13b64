// Replaces the global allocation functions of the program that links it.
#include "lauv/rt_tests/alloc_counter.hpp"

#include <execinfo.h>

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LAUV_RT_COUNT_MALLOC 0
#else
#define LAUV_RT_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}
#endif

namespace lauv::rt_tests::alloc {
namespace {

thread_local bool t_counted = false;
thread_local bool t_inside = false;  // backtrace() may allocate: do not recurse
std::atomic<bool> g_enabled{false};
std::atomic<std::uint64_t> g_count{0};
constexpr int kFrames = 32;
void* g_frames[kFrames];
std::atomic<int> g_frame_count{0};

void note() noexcept {
  if (!t_counted || t_inside || !g_enabled.load(std::memory_order_relaxed))
    return;
  if (g_count.fetch_add(1, std::memory_order_relaxed) == 0) {
    t_inside = true;
    g_frame_count.store(backtrace(g_frames, kFrames), std::memory_order_release);
    t_inside = false;
  }
}

[[maybe_unused]] const bool g_primed = [] {
  void* f[2];
  backtrace(f, 2);  // loads libgcc's unwinder now, not at the first counted allocation
  return true;
}();

}  // namespace

void count_this_thread(bool counted) noexcept {
  t_counted = counted;
}
void enable(bool on) noexcept {
  g_enabled.store(on, std::memory_order_relaxed);
}
std::uint64_t count() noexcept {
  return g_count.load(std::memory_order_relaxed);
}
void reset() noexcept {
  g_count.store(0, std::memory_order_relaxed);
  g_frame_count.store(0, std::memory_order_relaxed);
}
bool counts_malloc() noexcept {
  return LAUV_RT_COUNT_MALLOC != 0;
}

std::vector<std::string> first_backtrace() {
  const int n = g_frame_count.load(std::memory_order_acquire);
  std::vector<std::string> out;
  if (n <= 0)
    return out;
  char** names = backtrace_symbols(g_frames, n);
  for (int i = 0; i < n; ++i)
    out.emplace_back(names ? names[i] : "?");
  std::free(names);
  return out;
}

}  // namespace lauv::rt_tests::alloc

namespace {
using lauv::rt_tests::alloc::note;

void* allocate(std::size_t n) {
#if !LAUV_RT_COUNT_MALLOC
  note();
#endif
  void* p = std::malloc(n == 0 ? 1 : n);
  if (!p)
    throw std::bad_alloc();
  return p;
}
void* allocate_aligned(std::size_t n, std::align_val_t a) {
#if !LAUV_RT_COUNT_MALLOC
  note();
#endif
  void* p = std::aligned_alloc(static_cast<std::size_t>(a), (n + static_cast<std::size_t>(a) - 1) &
                                                                ~(static_cast<std::size_t>(a) - 1));
  if (!p)
    throw std::bad_alloc();
  return p;
}
}  // namespace

#if LAUV_RT_COUNT_MALLOC
extern "C" {
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  note();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
void free(void* p) {
  __libc_free(p);
}
}
#endif

void* operator new(std::size_t n) {
  return allocate(n);
}
void* operator new[](std::size_t n) {
  return allocate(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) {
  return allocate_aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocate_aligned(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
