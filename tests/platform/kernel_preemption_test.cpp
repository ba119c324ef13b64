#include "lauv/platform/kernel_preemption.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace lauv::platform {
namespace {

KernelPreemption classify(std::string version, std::string realtime = "",
                          std::string sched_preempt = "", std::string cmdline = "") {
  KernelPreemptionSources s;
  s.uname_release = "6.1.0-test";
  s.uname_version = std::move(version);
  s.sys_kernel_realtime = std::move(realtime);
  s.sched_preempt = std::move(sched_preempt);
  s.proc_cmdline = std::move(cmdline);
  return classify_kernel_preemption(s);
}

TEST(KernelPreemption, PreemptRtFromUnameOrSysfs) {
  EXPECT_EQ(classify("#1 SMP PREEMPT_RT Debian 6.1.76-1").model, PreemptionModel::kRealtime);
  EXPECT_EQ(classify("#2 SMP PREEMPT RT Sat Jan 9 21:09:05 CET 2016").model,
            PreemptionModel::kRealtime);
  EXPECT_EQ(classify("#1 SMP", "1").model, PreemptionModel::kRealtime);
  EXPECT_TRUE(classify("#1 SMP PREEMPT_RT").is_realtime());
  // Realtime wins over a dynamic mode shown in debugfs (6.12+ can build both).
  EXPECT_EQ(classify("#1 SMP PREEMPT_DYNAMIC PREEMPT_RT", "1", "(full)").model,
            PreemptionModel::kRealtime);
}

TEST(KernelPreemption, StaticBuildFlags) {
  EXPECT_EQ(classify("#1 SMP PREEMPT Debian 6.1.55-1").model, PreemptionModel::kFull);
  EXPECT_EQ(classify("#1 SMP PREEMPT_LAZY Tue").model, PreemptionModel::kLazy);
  EXPECT_EQ(classify("#1 SMP Debian 6.1.55-1 (2023-09-29)").model,
            PreemptionModel::kNoForcedPreemption);
  EXPECT_FALSE(classify("#1 SMP PREEMPT").dynamic);
  EXPECT_FALSE(classify("#1 SMP PREEMPT").is_realtime());
}

TEST(KernelPreemption, DynamicKernelModeFromDebugfsThenCmdline) {
  const std::string v = "#1 SMP PREEMPT_DYNAMIC @0";
  const auto unknown = classify(v);
  EXPECT_TRUE(unknown.dynamic);
  EXPECT_EQ(unknown.model, PreemptionModel::kUnknown);
  EXPECT_EQ(classify(v, "", "none voluntary (full) lazy").model, PreemptionModel::kFull);
  EXPECT_EQ(classify(v, "", "(none) voluntary full").model, PreemptionModel::kNone);
  EXPECT_EQ(classify(v, "", "", "root=/dev/vda preempt=voluntary quiet").model,
            PreemptionModel::kVoluntary);
  // debugfs is the current mode and beats the boot parameter.
  EXPECT_EQ(classify(v, "", "none (voluntary) full", "preempt=full").model,
            PreemptionModel::kVoluntary);
  // "preempt=" is only a mode on a dynamic kernel; elsewhere the build flag rules.
  EXPECT_EQ(classify("#1 SMP PREEMPT", "", "", "preempt=none").model, PreemptionModel::kFull);
}

TEST(KernelPreemption, SummaryNamesKernelModelAndConsequence) {
  const auto rt = classify("#1 SMP PREEMPT_RT");
  EXPECT_NE(rt.summary().find("6.1.0-test"), std::string::npos);
  EXPECT_NE(rt.summary().find("PREEMPT_RT"), std::string::npos);
  EXPECT_NE(rt.summary().find("real-time kernel"), std::string::npos);
  const auto dyn = classify("#1 SMP PREEMPT_DYNAMIC @0");
  EXPECT_NE(dyn.summary().find("not PREEMPT_RT"), std::string::npos);
  EXPECT_NE(dyn.summary().find("mode not visible"), std::string::npos);
}

TEST(KernelPreemption, DetectReadsThisKernelsVersion) {
  // /proc/sys/kernel/version is the same text as uname -v, read another way.
  std::ifstream in("/proc/sys/kernel/version");
  std::string expected;
  std::getline(in, expected);
  const auto k = detect_kernel_preemption();
  EXPECT_EQ(k.sources.uname_version, expected);
  EXPECT_FALSE(k.summary().empty());
}

}  // namespace
}  // namespace lauv::platform
