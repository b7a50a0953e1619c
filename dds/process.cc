#include "dds/process.h"

#include <fcntl.h>
#include <poll.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <mutex>

namespace dsim::dds {
namespace {
std::atomic<bool> g_stop_requested{false};
// A stop request also makes this pipe readable (the handler writes a byte that nobody reads
// until the next StopSignals), which wakes every StopForwarder at once: they block on it
// instead of polling the flag.
int g_stop_pipe[2] = {-1, -1};

void OpenStopPipe() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (::pipe2(g_stop_pipe, O_CLOEXEC | O_NONBLOCK) != 0) g_stop_pipe[0] = g_stop_pipe[1] = -1;
  });
}

extern "C" void OnStopSignal(int) {
  g_stop_requested = true;
  if (g_stop_pipe[1] >= 0) {
    const int saved = errno;
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(g_stop_pipe[1], &byte, 1);
    errno = saved;
  }
}
}  // namespace

StopSignals::StopSignals() {
  OpenStopPipe();
  g_stop_requested = false;
  char drain[64];
  while (g_stop_pipe[0] >= 0 && ::read(g_stop_pipe[0], drain, sizeof drain) > 0) {
  }
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool StopRequested() { return g_stop_requested; }

StopForwarder::StopForwarder(std::function<void()> stop) {
  OpenStopPipe();
  if (::pipe2(done_pipe_, O_CLOEXEC | O_NONBLOCK) != 0) done_pipe_[0] = done_pipe_[1] = -1;
  thread_ = std::thread([this, stop = std::move(stop)] {
    while (!g_stop_requested && !done_) {
      if (g_stop_pipe[0] < 0 || done_pipe_[0] < 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));  // no pipe: poll the flag
        continue;
      }
      pollfd fds[2] = {{g_stop_pipe[0], POLLIN, 0}, {done_pipe_[0], POLLIN, 0}};
      ::poll(fds, 2, 1000);
    }
    if (g_stop_requested) stop();
  });
}

StopForwarder::~StopForwarder() {
  done_ = true;
  if (done_pipe_[1] >= 0) {
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(done_pipe_[1], &byte, 1);
  }
  thread_.join();
  for (int fd : done_pipe_) {
    if (fd >= 0) ::close(fd);
  }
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
