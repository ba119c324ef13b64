#include "lauv/platform/kernel_preemption.hpp"

#include <sys/utsname.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>
#include <vector>

namespace lauv::platform {
namespace {

std::vector<std::string> split_words(std::string_view text) {
  std::vector<std::string> words;
  std::istringstream in{std::string(text)};
  for (std::string w; in >> w;)
    words.push_back(w);
  return words;
}

bool has_word(const std::vector<std::string>& words, std::string_view w) {
  for (const auto& x : words) {
    if (x == w)
      return true;
  }
  return false;
}

// A mode word as used by /sys/kernel/debug/sched/preempt and preempt=.
bool model_from_word(std::string_view w, PreemptionModel& out) {
  if (w == "none") {
    out = PreemptionModel::kNone;
  } else if (w == "voluntary") {
    out = PreemptionModel::kVoluntary;
  } else if (w == "full") {
    out = PreemptionModel::kFull;
  } else if (w == "lazy") {
    out = PreemptionModel::kLazy;
  } else {
    return false;
  }
  return true;
}

std::string read_file(const char* path) {
  std::ifstream in(path);
  if (!in)
    return {};
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  return s;
}

}  // namespace

const char* to_string(PreemptionModel model) noexcept {
  switch (model) {
    case PreemptionModel::kNoForcedPreemption:
      return "none or voluntary";
    case PreemptionModel::kNone:
      return "none";
    case PreemptionModel::kVoluntary:
      return "voluntary";
    case PreemptionModel::kFull:
      return "full";
    case PreemptionModel::kLazy:
      return "lazy";
    case PreemptionModel::kRealtime:
      return "PREEMPT_RT";
    case PreemptionModel::kUnknown:
      break;
  }
  return "unknown";
}

KernelPreemption classify_kernel_preemption(const KernelPreemptionSources& sources) {
  KernelPreemption k;
  k.sources = sources;
  const auto version = split_words(sources.uname_version);
  k.dynamic = has_word(version, "PREEMPT_DYNAMIC");

  bool rt = trim(sources.sys_kernel_realtime) == "1" || has_word(version, "PREEMPT_RT");
  for (std::size_t i = 0; i + 1 < version.size(); ++i) {  // old RT patches: "PREEMPT RT"
    if (version[i] == "PREEMPT" && version[i + 1] == "RT")
      rt = true;
  }
  if (rt) {
    k.model = PreemptionModel::kRealtime;
    return k;
  }

  // The current mode of a dynamic kernel: "none voluntary (full) lazy".
  for (const auto& w : split_words(sources.sched_preempt)) {
    if (w.size() > 2 && w.front() == '(' && w.back() == ')' &&
        model_from_word(std::string_view(w).substr(1, w.size() - 2), k.model)) {
      return k;
    }
  }
  if (k.dynamic) {
    for (const auto& w : split_words(sources.proc_cmdline)) {
      if (w.rfind("preempt=", 0) == 0 && model_from_word(std::string_view(w).substr(8), k.model)) {
        return k;
      }
    }
    k.model = PreemptionModel::kUnknown;
    return k;
  }
  if (has_word(version, "PREEMPT_LAZY")) {
    k.model = PreemptionModel::kLazy;
  } else if (has_word(version, "PREEMPT")) {
    k.model = PreemptionModel::kFull;
  } else {
    k.model = PreemptionModel::kNoForcedPreemption;
  }
  return k;
}

std::string KernelPreemption::summary() const {
  std::string s = "kernel " + (sources.uname_release.empty() ? "?" : sources.uname_release) + " (" +
                  sources.uname_version + "): preemption ";
  if (model == PreemptionModel::kUnknown) {
    s += "dynamic, current mode not visible (mount debugfs for /sys/kernel/debug/sched/preempt)";
  } else {
    s += to_string(model);
    if (dynamic)
      s += " (PREEMPT_DYNAMIC)";
  }
  if (is_realtime()) {
    s += "; real-time kernel";
  } else {
    s += "; not PREEMPT_RT: expect wake-up latency tails of up to milliseconds";
  }
  return s;
}

KernelPreemption detect_kernel_preemption() {
  KernelPreemptionSources src;
  utsname u{};
  if (uname(&u) == 0) {
    src.uname_release = u.release;
    src.uname_version = u.version;
  }
  src.sys_kernel_realtime = trim(read_file("/sys/kernel/realtime"));
  src.sched_preempt = trim(read_file("/sys/kernel/debug/sched/preempt"));
  src.proc_cmdline = trim(read_file("/proc/cmdline"));
  return classify_kernel_preemption(src);
}

}  // namespace lauv::platform
