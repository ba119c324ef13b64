// lauv::cli: the parse result and the checks every program's options share.
#include "lauv/cli/command_line.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_dir.hpp"

namespace lauv::cli {
namespace {

namespace fs = std::filesystem;

struct Parsed {
  std::optional<int> code;
  std::string err;
};

// Parses `args` into a fresh application the test builds with `add`.
template <class Add>
Parsed parse_with(std::vector<std::string> args, Add add) {
  CLI::App app{"test program", "prog"};
  use_conventions(app, "0 ok");
  add(app);
  std::vector<const char*> argv{"prog"};
  for (const std::string& a : args)
    argv.push_back(a.c_str());
  testing::internal::CaptureStderr();
  Parsed p;
  p.code = parse(app, static_cast<int>(argv.size()), argv.data());
  p.err = testing::internal::GetCapturedStderr();
  return p;
}

TEST(Parse, AnUnknownOptionIsNamedBeforeAMissingRequiredOne) {
  std::string config;
  const Parsed p = parse_with(
      {"--bogus"}, [&](CLI::App& app) { app.add_option("--config", config)->required(); });
  EXPECT_EQ(p.code, kExitUsage);
  EXPECT_NE(p.err.find("prog: unknown argument: --bogus"), std::string::npos) << p.err;
  EXPECT_EQ(p.err.find("required"), std::string::npos) << p.err;
}

TEST(Parse, AMissingRequiredOptionIsAUsageError) {
  std::string config;
  const Parsed p =
      parse_with({}, [&](CLI::App& app) { app.add_option("--config", config)->required(); });
  EXPECT_EQ(p.code, kExitUsage);
  EXPECT_NE(p.err.find("prog: --config is required"), std::string::npos) << p.err;
}

TEST(Parse, HelpExitsZeroAndAGoodLineRuns) {
  int n = 0;
  EXPECT_EQ(parse_with({"--help"}, [&](CLI::App& app) { app.add_option("-n", n); }).code, kExitOk);
  const Parsed p = parse_with({"-n", "3"}, [&](CLI::App& app) { app.add_option("-n", n); });
  EXPECT_EQ(p.code, std::nullopt);
  EXPECT_EQ(n, 3);
}

TEST(DomainId, ZeroTo232AreTakenAnythingElseIsRefused) {
  for (const char* ok : {"0", "73", "232"}) {
    std::uint32_t id = 99;
    EXPECT_EQ(parse_with({"--domain", ok},
                         [&](CLI::App& app) { app.add_option("--domain", id)->check(domain_id()); })
                  .code,
              std::nullopt)
        << ok;
    EXPECT_EQ(std::to_string(id), ok);
  }
  for (const char* bad : {"233", "4294967296", "-1", "7x", ""}) {
    std::uint32_t id = 0;
    const Parsed p = parse_with({"--domain", bad}, [&](CLI::App& app) {
      app.add_option("--domain", id)->check(domain_id());
    });
    EXPECT_EQ(p.code, kExitUsage) << bad;
    EXPECT_NE(p.err.find("0..232"), std::string::npos) << p.err;
  }
}

TEST(VehicleName, TheOneRuleOfTheTopicCatalogue) {
  for (const char* bad : {"_x", "1bad", "lauv-1", ""}) {
    std::string name;
    const Parsed p = parse_with({"--vehicle", bad}, [&](CLI::App& app) {
      app.add_option("--vehicle", name)->check(vehicle_name());
    });
    EXPECT_EQ(p.code, kExitUsage) << bad;
    EXPECT_NE(p.err.find("starting with a letter"), std::string::npos) << p.err;
  }
  std::string name;
  EXPECT_EQ(
      parse_with({"--vehicle", "lauv_2"},
                 [&](CLI::App& app) { app.add_option("--vehicle", name)->check(vehicle_name()); })
          .code,
      std::nullopt);
}

class Files : public ::testing::Test {
 protected:
  test_support::TestDir dir_;
};

TEST_F(Files, AMissingInputFileExits66NamingOptionAndFile) {
  const std::string missing = (dir_ / "missing.yaml").string();
  std::string path;
  const Parsed p = parse_with({"--config", missing}, [&](CLI::App& app) {
    app.add_option("--config", path)->check(input_file("--config"));
  });
  EXPECT_EQ(p.code, kExitNoInput);
  EXPECT_NE(p.err.find("--config: " + missing + ": no such file"), std::string::npos) << p.err;
  // A folder is not a file either.
  const Parsed d = parse_with({"--config", dir_.path().string()}, [&](CLI::App& app) {
    app.add_option("--config", path)->check(input_file("--config"));
  });
  EXPECT_EQ(d.code, kExitNoInput);
}

TEST_F(Files, AnExistingInputFileAndAnEmptyBuiltInChoicePass) {
  const std::string there = dir_.write("there.yaml", "a: 1\n").string();
  std::string path;
  EXPECT_EQ(parse_with({"--config", there},
                       [&](CLI::App& app) {
                         app.add_option("--config", path)->check(input_file("--config"));
                       })
                .code,
            std::nullopt);
  EXPECT_EQ(parse_with({"--profile", ""},
                       [&](CLI::App& app) {
                         app.add_option("--profile", path)
                             ->check(input_file("--profile", EmptyValue::kMeansBuiltIn));
                       })
                .code,
            std::nullopt);
  EXPECT_EQ(parse_with({"--config", ""},
                       [&](CLI::App& app) {
                         app.add_option("--config", path)->check(input_file("--config"));
                       })
                .code,
            kExitNoInput);
}

TEST_F(Files, AnOutputFileThatCannotBeCreatedExits73AndOneThatCanIsKept) {
  std::string path;
  const std::string nowhere = (dir_ / "no-such-folder" / "x.json").string();
  const Parsed p = parse_with({"--json", nowhere}, [&](CLI::App& app) {
    app.add_option("--json", path)->check(output_file("--json"));
  });
  EXPECT_EQ(p.code, kExitCantCreate);
  EXPECT_NE(p.err.find("--json: " + nowhere + ": cannot be created"), std::string::npos) << p.err;
  // An existing file keeps its content until the program writes it.
  const std::string kept = dir_.write("kept.json", "{}\n").string();
  EXPECT_EQ(parse_with({"--json", kept},
                       [&](CLI::App& app) {
                         app.add_option("--json", path)->check(output_file("--json"));
                       })
                .code,
            std::nullopt);
  EXPECT_EQ(fs::file_size(kept), 3u);
}

}  // namespace
}  // namespace lauv::cli
