// ODE's errors, debug assertions and messages, routed into the project's own
// error path. ODE's default handlers print and call abort(): a vehicle file
// that ODE cannot integrate (a mass matrix its Cholesky factorisation
// refuses, say) would kill the daemon with SIGABRT. Once installed, the
// handlers turn an ODE error or a failed assertion (dError, dDebug, dUASSERT)
// into an OdeError exception that the world catches (World::add_vehicle,
// World::step), and count ODE's messages (dMessage, e.g. "LCP internal
// error"), keeping the last one, so that the caller reports them.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace lauv::model {

/// An ODE error or assertion failure: ODE's number and its formatted message.
class OdeError : public std::runtime_error {
 public:
  OdeError(int number, const std::string& message);
  int number() const noexcept { return number_; }

 private:
  int number_;
};

/// Installs the handlers, once per process (every World does so before it
/// calls into ODE). Thread-safe.
void install_ode_handlers();

/// ODE's messages on this thread since it started: the count and the last one
/// (formatted into a fixed buffer, without allocating: a message may come
/// from the loop thread's dWorldStep).
std::uint64_t ode_message_count() noexcept;
const char* last_ode_message() noexcept;

}  // namespace lauv::model
