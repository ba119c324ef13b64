// `lauvsim record-info FILE.mcap`: what a recording holds (channels, their
// types and message counts, time span) and whether it was closed properly or
// cut short (a killed daemon), and up to which chunk it is valid. Reads with
// the tolerant scanner of recording/, so a truncated file is still described.
// Exit 0 for a properly closed file, 1 for a truncated or corrupt one (after
// printing what is valid) or one that is not an MCAP file.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/recording/mcap_reader.hpp"

namespace lauv::tools {

namespace {

struct RecordInfoArgs {
  std::string file;
  bool json = false;
};

std::string seconds_text(std::uint64_t first_ns, std::uint64_t last_ns) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << static_cast<double>(last_ns - first_ns) * 1e-9 << " s";
  return s.str();
}

std::string validity_text(const recording::McapReadResult& r) {
  std::ostringstream s;
  if (r.valid_chunks > 0)
    s << "valid up to chunk " << r.valid_chunks;
  else
    s << "no complete chunk";
  s << " (valid bytes 0.." << r.valid_bytes << " of " << r.file_size << ")";
  return s.str();
}

void run_record_info(const RecordInfoArgs& args) {
  using recording::McapStatus;
  const recording::McapReadResult r = recording::read_mcap(args.file, {.keep_messages = false});
  const bool closed = r.status == McapStatus::kClosed;
  if (args.json) {
    nlohmann::json channels = nlohmann::json::array();
    for (const auto& c : r.channels) {
      const auto* s = r.schema(c.schema_id);
      channels.push_back({{"id", c.id},
                          {"topic", c.topic},
                          {"type", s != nullptr ? s->name : ""},
                          {"schema_encoding", s != nullptr ? s->encoding : ""},
                          {"message_encoding", c.message_encoding},
                          {"messages", c.message_count}});
    }
    std::cout << nlohmann::json{{"file", args.file},
                                {"status", recording::to_string(r.status)},
                                {"reason", r.reason},
                                {"profile", r.profile},
                                {"library", r.library},
                                {"file_size", r.file_size},
                                {"valid_bytes", r.valid_bytes},
                                {"valid_chunks", r.valid_chunks},
                                {"messages", r.message_count},
                                {"first_log_time_ns", r.first_log_time},
                                {"last_log_time_ns", r.last_log_time},
                                {"channels", channels}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << args.file << ": MCAP, " << r.file_size << " bytes, library \"" << r.library
              << "\"";
    if (!r.profile.empty())
      std::cout << ", profile \"" << r.profile << "\"";
    std::cout << "\n";
    if (closed)
      std::cout << "status: closed properly\n";
    else
      std::cout << "status: " << (r.status == McapStatus::kTruncated ? "TRUNCATED" : "CORRUPT")
                << ", " << validity_text(r) << ": " << r.reason << "\n";
    std::cout << std::left << "  " << std::setw(5) << "id" << std::setw(32) << "topic"
              << std::setw(32) << "type" << std::setw(10) << "encoding"
              << "messages\n";
    for (const auto& c : r.channels) {
      const auto* s = r.schema(c.schema_id);
      std::cout << "  " << std::setw(5) << c.id << std::setw(32) << c.topic << std::setw(32)
                << (s != nullptr ? s->name : "(no schema)") << std::setw(10) << c.message_encoding
                << c.message_count << "\n";
    }
    std::cout << r.message_count << " messages in " << r.valid_chunks << " chunks";
    if (r.message_count > 0)
      std::cout << ", log time span " << seconds_text(r.first_log_time, r.last_log_time);
    std::cout << "\n";
  }
  if (!closed)
    throw CommandFailed("recording '" + args.file + "' was not closed properly (" +
                        recording::to_string(r.status) + "): " + validity_text(r));
}

}  // namespace

void add_record_info_command(CLI::App& app) {
  auto args = std::make_shared<RecordInfoArgs>();
  CLI::App* sub = app.add_subcommand(
      "record-info",
      "Channels, types and message counts of an MCAP recording (lauvsimd --record), and "
      "whether it was closed properly or truncated");
  sub->add_option("file", args->file, "The recording (FILE.mcap)")
      ->required()
      ->check(lauv::cli::input_file("FILE"));
  sub->add_flag("--json", args->json, "Print the result as JSON");
  sub->callback([args] { run_record_info(*args); });
}

}  // namespace lauv::tools
