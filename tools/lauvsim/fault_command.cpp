// `lauvsim fault`: injects a fault into a running lauvsimd on lauvsim/fault
// (docs/faults.md) and waits for the daemon to announce it on
// <vehicle>/faults, or ends one with --clear. The parameters are the
// scenario file's keys, as options; the daemon checks them as it checks a
// scenario's, and logs why it refuses one.
#include <chrono>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "commands.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/dds/domain.hpp"
#include "lauv/dds/endpoint.hpp"
#include "lauv/drivers/fault.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/idl/bounded_string.hpp"

namespace lauv::tools {
namespace {

struct FaultArgs {
  std::string vehicle;
  drivers::FaultKind kind = lauv_msg_FAULT_STUCK;
  bool kind_given = false;
  std::string device, field;
  int element = -1;
  int fin = -1;
  std::map<std::string, double> parameters;  // by the scenario file's key
  double duration = 0.0;
  int clear = -1;
  std::uint32_t domain = dds::kDefaultDomain;
  std::string profile;
  dds::SecurityFiles security;  // --security DIR's files; none: off
  double timeout = 10.0;
};

using Clock = std::chrono::steady_clock;

std::string seconds(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

bool wait_until(const std::function<bool()>& done, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (Clock::now() > deadline)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

lauv_msg_FaultCommand command_of(const FaultArgs& a) {
  lauv_msg_FaultCommand c{};
  c.clear_id = a.clear;
  c.kind = a.kind;
  idl::set_bounded_text(c.device, a.device);
  idl::set_bounded_text(c.field, a.field);
  c.element = a.element;
  c.fin = a.fin;
  c.duration = a.duration;
  for (const drivers::FaultParameter& p : drivers::fault_parameters()) {
    const auto it = a.parameters.find(p.key);
    if (it == a.parameters.end())
      continue;
    if (p.kind != a.kind)
      throw CLI::ValidationError("--" + std::string(p.key), std::string("is not a parameter of ") +
                                                                drivers::fault_kind_name(a.kind));
    if (p.is_rate) {
      c.rate = it->second * p.scale;
    } else {
      c.has_value = true;
      c.value = it->second * p.scale;
    }
  }
  return c;
}

void run_fault(const FaultArgs& a) {
  if (a.clear < 0 && !a.kind_given)
    throw CLI::ValidationError("KIND", "a fault needs its kind (or --clear ID)");
  lauv_msg_FaultCommand command = command_of(a);
  dds::DomainConfig domain;
  domain.domain_id = a.domain;
  domain.profile = a.profile;
  domain.security = a.security;
  dds::Participant participant(domain);
  dds::Writer<lauv_msg_FaultCommand> writer(participant, drivers::topic::kFault,
                                            dds::StreamKind::kProtocol);
  dds::Reader<lauv_msg_FaultState> states(participant, dds::vehicle_topic(a.vehicle, "faults"),
                                          dds::StreamKind::kEvent);
  dds::Reader<lauv_msg_SimClock> clock(participant, drivers::topic::kClock,
                                       dds::StreamKind::kLatched);
  // The daemon must hear us, and we must know its time: announcements from
  // before the command (kept for late joiners) are not its answer.
  lauv_msg_SimClock now{};
  bool have_clock = false;
  if (!wait_until(
          [&] {
            for (lauv_msg_SimClock c; clock.take_one(c);) {
              now = c;
              have_clock = true;
            }
            return have_clock && writer.matched() > 0 && states.matched() > 0;
          },
          a.timeout))
    throw CommandFailed("no lauvsimd answers on domain " + std::to_string(a.domain) + " within " +
                        seconds(a.timeout) + " (its clock, " + drivers::topic::kFault + " and " +
                        a.vehicle + "/faults)");
  drivers::fill_header(command.header, a.vehicle.c_str(), now.header.sim_time_ns);
  if (!writer.write(command))
    throw CommandFailed("could not write the fault command");
  std::optional<lauv_msg_FaultState> answer;
  const bool confirmed = wait_until(
      [&] {
        for (lauv_msg_FaultState s; states.take_one(s);) {
          if (s.header.sim_time_ns <= now.header.sim_time_ns)
            continue;
          const bool match = a.clear >= 0 ? !s.active && s.id == static_cast<std::uint32_t>(a.clear)
                                          : s.active && s.kind == a.kind;
          if (match)
            answer = s;
        }
        return answer.has_value();
      },
      a.timeout);
  if (!confirmed)
    throw CommandFailed("lauvsimd did not announce the fault within " + seconds(a.timeout) +
                        ": it refused it (its log says why) or its sim time is not advancing");
  std::cout << a.vehicle << ": fault " << answer->id << " ("
            << drivers::fault_kind_name(answer->kind) << " on " << answer->target << ") "
            << (answer->active ? "started" : "ended")
            << " at t=" << static_cast<double>(answer->header.sim_time_ns) * 1e-9 << " s\n";
}

}  // namespace

void add_fault_command(CLI::App& app) {
  auto a = std::make_shared<FaultArgs>();
  CLI::App* sub = app.add_subcommand(
      "fault",
      "Injects a fault into a running lauvsimd (lauvsim/fault, docs/faults.md) and waits "
      "until it acts; --clear ends one");
  sub->add_option("vehicle", a->vehicle, "The vehicle")->required()->check(cli::vehicle_name());
  std::map<std::string, drivers::FaultKind> kinds;
  for (const auto& [name, kind] :
       std::initializer_list<std::pair<const char*, drivers::FaultKind>> LAUV_FAULT_KIND_NAMES)
    kinds[name] = kind;
  sub->add_option_function<std::string>(
         "kind",
         [a, kinds](const std::string& k) {
           a->kind = kinds.at(k);
           a->kind_given = true;
         },
         "The kind of fault (stuck, bias, ..., leak)")
      ->check(CLI::IsMember(kinds));
  sub->add_option("--device", a->device, "Sensor faults: the device (imu, depth, ...)");
  sub->add_option("--field", a->field, "bias, drift, noise, spikes: the field");
  sub->add_option("--element", a->element, "An element of an array field (default: all)");
  sub->add_option("--fin", a->fin, "Fin faults: the fin, 0..3");
  for (const drivers::FaultParameter& p : drivers::fault_parameters()) {
    std::string option = std::string("--") + p.key;
    for (char& ch : option)
      if (ch == '_')
        ch = '-';
    const std::string key = p.key;
    sub->add_option_function<double>(
        option, [a, key](double v) { a->parameters[key] = v; }, p.doc);
  }
  sub->add_option("--duration", a->duration, "How long, s (default 0: to the end of the run)")
      ->check(CLI::Range(0.0, 1e7));
  sub->add_option("--clear", a->clear, "End fault ID (as announced) instead of starting one")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--domain", a->domain, "DDS domain id (73: lauvsimd's default)")
      ->check(cli::domain_id());
  sub->add_option("--profile", a->profile, "Cyclone XML profile; \"\": loopback")
      ->check(cli::input_file("--profile", cli::EmptyValue::kMeansBuiltIn));
  cli::add_security_option(*sub, a->security);
  sub->add_option("--timeout", a->timeout, "How long to wait for the daemon, s")
      ->check(CLI::Range(0.1, 600.0));
  sub->callback([a] { run_fault(*a); });
}

}  // namespace lauv::tools
