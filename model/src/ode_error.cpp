#include "lauv/model/ode_error.hpp"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace lauv::model {
namespace {

thread_local std::uint64_t message_count = 0;
thread_local char last_message[256] = "";

std::string format(const char* kind, int number, const char* fmt, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, fmt, ap);
  return std::string("ODE ") + kind + " " + std::to_string(number) + ": " + text;
}

// ODE's code after dError/dDebug does not expect them to return: they throw.
// libode is C++ built with exceptions, so the unwinding crosses it safely; the
// world that was in the call is then marked failed and never stepped again.
void on_error(int number, const char* fmt, va_list ap) {
  throw OdeError(number, format("error", number, fmt, ap));
}

void on_debug(int number, const char* fmt, va_list ap) {
  throw OdeError(number, format("assertion", number, fmt, ap));
}

void on_message(int number, const char* fmt, va_list ap) {
  const int n = std::snprintf(last_message, sizeof last_message, "ODE message %d: ", number);
  if (n > 0 && static_cast<std::size_t>(n) < sizeof last_message)
    std::vsnprintf(last_message + n, sizeof last_message - static_cast<std::size_t>(n), fmt, ap);
  ++message_count;
}

}  // namespace

OdeError::OdeError(int number, const std::string& message)
    : std::runtime_error(message), number_(number) {}

void install_ode_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(on_error);
    dSetDebugHandler(on_debug);
    dSetMessageHandler(on_message);
  });
}

std::uint64_t ode_message_count() noexcept {
  return message_count;
}

const char* last_ode_message() noexcept {
  return last_message;
}

}  // namespace lauv::model
