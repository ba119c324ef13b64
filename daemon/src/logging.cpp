#include "lauv/daemon/logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/sinks/systemd_sink.h>

#include <cstdlib>

namespace lauv::daemon {

std::string setup_logging(const LoggingConfig& config) {
  LogSink sink = config.sink;
  if (sink == LogSink::kAuto) {
    // systemd sets JOURNAL_STREAM when stdout/stderr go to the journal.
    sink = std::getenv("JOURNAL_STREAM") ? LogSink::kJournal : LogSink::kConsole;
  }
  std::shared_ptr<spdlog::logger> logger;
  std::string name;
  switch (sink) {
    case LogSink::kJournal:
      logger = std::make_shared<spdlog::logger>(
          "lauvsimd", std::make_shared<spdlog::sinks::systemd_sink_mt>("lauvsimd"));
      logger->set_pattern("%v");  // the journal stamps time, level and unit itself
      name = "journal";
      break;
    case LogSink::kFile:
      logger = std::make_shared<spdlog::logger>(
          "lauvsimd",
          std::make_shared<spdlog::sinks::basic_file_sink_mt>(config.file.string(), false));
      logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e %l %v");
      name = "file " + config.file.string();
      break;
    default:
      logger = std::make_shared<spdlog::logger>("lauvsimd",
                                                std::make_shared<spdlog::sinks::stderr_sink_mt>());
      logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e lauvsimd %l: %v");
      name = "console";
      break;
  }
  logger->set_level(spdlog::level::from_str(config.level));
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
  return name;
}

}  // namespace lauv::daemon
