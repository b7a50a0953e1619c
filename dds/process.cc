#include "dds/process.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <cstdio>

namespace dsim::dds {
namespace {
std::atomic<bool> g_stop_requested{false};
extern "C" void OnStopSignal(int) { g_stop_requested = true; }
}  // namespace

StopSignals::StopSignals() {
  g_stop_requested = false;
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool StopRequested() { return g_stop_requested; }

StopForwarder::StopForwarder(std::function<void()> stop)
    : thread_([this, stop = std::move(stop)] {
        while (!g_stop_requested && !done_)
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (g_stop_requested) stop();
      }) {}

StopForwarder::~StopForwarder() {
  done_ = true;
  thread_.join();
}

Process::Process(std::string name, const std::string& description)
    : name_(std::move(name)), app_(description) {
  auto logger = spdlog::get(name_);
  spdlog::set_default_logger(logger ? logger : spdlog::stderr_color_mt(name_));
  AddProcessFlags(app_, flags_);
}

std::optional<int> Process::Parse(int argc, char** argv, const std::string& role, int node_id) {
  return Parse(argc, argv, role, [node_id] { return node_id; });
}

std::optional<int> Process::Parse(int argc, char** argv, const std::string& role,
                                  const std::function<int()>& node_id) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app_.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (%s)\n", name_.c_str(), e.what(), usage_hint_.c_str());
    return kExitUsage;
  }
  if (const std::string refusal = UseSecurity(flags_, name_, role, node_id()); !refusal.empty()) {
    std::fprintf(stderr, "%s\n", refusal.c_str());
    return kExitUsage;
  }
  return std::nullopt;
}

int Process::Run(const std::function<int()>& body, int (*exit_code_of)(const std::exception&)) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name_.c_str(), e.what());
    return exit_code_of(e);
  }
}

int Process::Usage(const std::string& message) const {
  std::fprintf(stderr, "%s: %s\n", name_.c_str(), message.c_str());
  return kExitUsage;
}

}  // namespace dsim::dds
