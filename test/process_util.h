#pragma once
// Helpers for tests that run the project's processes: run a command line to completion
// with stdout and stderr captured, or start one in the background and signal it.
#include <signal.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace dsim::test {

struct ProcessResult {
  int exit_code = -1;     // exit status, or -1 if killed by a signal
  int signal = 0;         // the signal that ended it, if any
  std::string out, err;   // captured stdout and stderr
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

 private:
  pid_t pid_ = -1;
  std::string out_path_, err_path_;
  bool reaped_ = false;
};

std::string ReadFile(const std::string& path);
// Waits until the file at `path` has at least `lines` lines; fails the test otherwise.
void WaitForLines(const std::string& path, size_t lines, double timeout_s = 60);
std::vector<std::string> ReadLines(const std::string& path);
// A fresh directory under the build tree's test area.
std::string TempDir(const std::string& name);
std::string Bin(const std::string& name);    // <build>/bin/<name>
std::string Source(const std::string& rel);  // <source>/<rel>

}  // namespace dsim::test
