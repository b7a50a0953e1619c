#pragma once
// Helpers for tests that run the project's processes: run a command line to completion
// with stdout and stderr captured, or start one in the background and signal it.
#include <signal.h>
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace dsim::test {

struct ProcessResult {
  int exit_code = -1;    // exit status, or -1 if killed by a signal
  int signal = 0;        // the signal that ended it, if any
  std::string out, err;  // captured stdout and stderr
};

// Runs argv[0] with argv (no shell), waits, captures both streams.
ProcessResult RunProcess(const std::vector<std::string>& argv);

// A child process started in the background; killed (SIGKILL) and reaped on destruction
// if still running.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  void Signal(int sig) { ::kill(pid_, sig); }
  // Waits up to timeout_s; returns the result, or exit_code -1 and signal 0 on timeout.
  ProcessResult Wait(double timeout_s);
  pid_t pid() const { return pid_; }
  // The files its stdout and stderr go to, to wait on what it prints while it runs.
  const std::string& out_path() const { return out_path_; }
  const std::string& err_path() const { return err_path_; }

 private:
  pid_t pid_ = -1;
  std::string out_path_, err_path_;
  bool reaped_ = false;
};

std::string ReadFile(const std::string& path);
// Waits until the file at `path` has at least `lines` lines; fails the test otherwise.
void WaitForLines(const std::string& path, size_t lines, double timeout_s = 60);
std::vector<std::string> ReadLines(const std::string& path);
// Waits until the file at `path` contains `text`; fails the test and returns false otherwise.
bool WaitForText(const std::string& path, const std::string& text, double timeout_s = 60);
// A fresh directory under the build tree's test area.
std::string TempDir(const std::string& name);
std::string Bin(const std::string& name);    // <build>/bin/<name>
std::string Source(const std::string& rel);  // <source>/<rel>

// A DDS domain id of this test process's own, 10..220: tests run in parallel (ctest -j), each
// in its own process, so the id follows the process id (as Fast DDS's own tests do). `salt`
// moves it for a test binary that is often started beside another one at once.
int Domain(int salt = 0);

// Polls `done` every `poll_s` until it holds or `timeout_s` passes; returns whether it held.
bool WaitUntil(const std::function<bool()>& done, double timeout_s, double poll_s = 0.02);

}  // namespace dsim::test
