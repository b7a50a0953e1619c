#pragma once
// The skeleton every dsim process main shares (sim_node, predictor_node, sensor_source,
// sound_node, render_node): a stderr logger named after the process, CLI11 with the DDS flags
// (--domain, --qos, --security, --peers, --discovery-server), the process's identity under
// --security, SIGINT/SIGTERM as a stop request, and the exit codes:
//   0  done (also after --help);
//   2  a usage error: bad flags, no identity for this process under --security, or what the
//      process's own policy counts as bad input (a scene, a trace);
//   1  anything else that failed at run time (DDS above all).
// A main adds its own options to app(), calls Parse, then Run with its body. For the
// project's own mains (not installed: it needs CLI11).
#include <CLI/CLI.hpp>
#include <atomic>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "dds/process_flags.h"

namespace dsim::dds {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// The exit code for an exception that leaves a process's body. UsageIf<T...>: 2 for an
// exception of one of the listed types, 1 for any other; FailureIf<T...>: 1 for the listed
// types, 2 for any other.
template <class... UsageErrors>
int UsageIf(const std::exception& e) {
  return ((dynamic_cast<const UsageErrors*>(&e) != nullptr) || ...) ? kExitUsage : kExitFailure;
}
template <class... Failures>
int FailureIf(const std::exception& e) {
  return ((dynamic_cast<const Failures*>(&e) != nullptr) || ...) ? kExitFailure : kExitUsage;
}

// SIGINT and SIGTERM, while an object lives, ask the process to stop (StopRequested()); when
// it goes, their default action is back. The handler only sets a flag.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};
// Whether SIGINT or SIGTERM came since a StopSignals was made.
bool StopRequested();

// Calls `stop` (in its own thread, as soon as the signal's handler has run) once
// StopRequested(), for a node whose Run() returns on Stop(); joined on destruction, whatever
// happened. Its thread sleeps until a stop request or its destruction (no polling).
class StopForwarder {
 public:
  explicit StopForwarder(std::function<void()> stop);
  ~StopForwarder();
  StopForwarder(const StopForwarder&) = delete;
  StopForwarder& operator=(const StopForwarder&) = delete;

 private:
  std::atomic<bool> done_{false};
  int done_pipe_[2] = {-1, -1};  // written on destruction: wakes the thread
  std::thread thread_;
};

class Process {
 public:
  // Logs to stderr as `name`; app() has `description` and the DDS flags.
  Process(std::string name, const std::string& description);

  CLI::App& app() { return app_; }
  // The DDS flags as parsed; with --security, identity is this process's identity directory.
  const ProcessFlags& flags() const { return flags_; }
  const std::string& name() const { return name_; }
  // What a flag error tells the user to read ("see --help" unless set).
  void set_usage_hint(std::string hint) { usage_hint_ = std::move(hint); }

  // Parses argv (and runs app()'s callbacks, which may throw CLI::ValidationError), then takes
  // the identity of `role` (and node_id > 0: DIR/<role>_<node_id>/) under --security. Returns
  // nothing to go on, or the exit code to return now: 0 after --help (printed), 2 after
  // "<name>: <what> (<hint>)" for a bad flag or "<name>: ..." for a missing identity.
  std::optional<int> Parse(int argc, char** argv, const std::string& role, int node_id = 0);
  // As above for a process whose node id is one of its flags: node_id() is read after parsing.
  std::optional<int> Parse(int argc, char** argv, const std::string& role,
                           const std::function<int()>& node_id);

  // Runs body and returns what it returns; an exception out of it is printed as
  // "<name>: <what>" and returns exit_code_of(it) (UsageIf, FailureIf).
  int Run(const std::function<int()>& body, int (*exit_code_of)(const std::exception&));

  // Runs a node class (configure in the constructor, Run() until done or Stop()) as the body:
  // the DDS flags into `options` (domain, qos_file, discovery), SIGINT/SIGTERM from its
  // construction on forwarded to its Stop(), Run()'s result the exit code.
  template <class Node, class Options>
  int RunNode(Options options, int (*exit_code_of)(const std::exception&)) {
    return Run(
        [&] {
          options.domain = flags_.domain;
          options.qos_file = flags_.qos;
          options.discovery = flags_.discovery();
          const StopSignals signals;
          Node node(options);
          const StopForwarder forward([&] { node.Stop(); });
          return node.Run();
        },
        exit_code_of);
  }

  // Prints "<name>: <message>" and returns kExitUsage.
  int Usage(const std::string& message) const;

 private:
  std::string name_;
  std::string usage_hint_ = "see --help";
  CLI::App app_;
  ProcessFlags flags_;
};

}  // namespace dsim::dds
