#include "test/support/process_util.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace dsim::test {
namespace {

pid_t Spawn(const std::vector<std::string>& argv, const std::string& out, const std::string& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fo, 1);
    ::dup2(fe, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

ProcessResult Decode(int status, const std::string& out, const std::string& err) {
  ProcessResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  return r;
}

int counter = 0;

}  // namespace

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WaitForLines(const std::string& path, size_t lines, double timeout_s) {
  if (WaitUntil([&] { return ReadLines(path).size() >= lines; }, timeout_s)) return;
  ADD_FAILURE() << path << " did not reach " << lines << " lines within " << timeout_s << " s";
}

bool WaitForText(const std::string& path, const std::string& text, double timeout_s) {
  if (WaitUntil([&] { return ReadFile(path).find(text) != std::string::npos; }, timeout_s))
    return true;
  ADD_FAILURE() << path << " did not show \"" << text << "\" within " << timeout_s
                << " s; it has:\n"
                << ReadFile(path);
  return false;
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string TempDir(const std::string& name) {
  const std::string dir = std::string(DSIM_BINARY_DIR) + "/test_tmp/" + name + "_" +
                          std::to_string(::getpid()) + "_" + std::to_string(counter++);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Bin(const std::string& name) { return std::string(DSIM_BINARY_DIR) + "/bin/" + name; }
std::string Source(const std::string& rel) { return std::string(DSIM_SOURCE_DIR) + "/" + rel; }

ProcessResult RunProcess(const std::vector<std::string>& argv) {
  const std::string dir = TempDir("run");
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const pid_t pid = Spawn(argv, out, err);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return Decode(status, out, err);
}

Child::Child(const std::vector<std::string>& argv) {
  const std::string dir = TempDir("child");
  out_path_ = dir + "/stdout";
  err_path_ = dir + "/stderr";
  pid_ = Spawn(argv, out_path_, err_path_);
}

Child::~Child() {
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status;
    ::waitpid(pid_, &status, 0);
  }
}

ProcessResult Child::Wait(double timeout_s) {
  int status = 0;
  if (!WaitUntil([&] { return ::waitpid(pid_, &status, WNOHANG) == pid_; }, timeout_s, 0.01))
    return ProcessResult{};
  reaped_ = true;
  return Decode(status, out_path_, err_path_);
}

int Domain(int salt) { return 10 + static_cast<int>((::getpid() + salt) % 211); }

bool WaitUntil(const std::function<bool()>& done, double timeout_s, double poll_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
}

}  // namespace dsim::test
