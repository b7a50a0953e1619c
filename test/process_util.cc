#include "test/process_util.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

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
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(path) && ReadLines(path).size() >= lines) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ADD_FAILURE() << path << " did not reach " << lines << " lines within " << timeout_s << " s";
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
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped_ = true;
      return Decode(status, out_path_, err_path_);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ProcessResult{};
}

}  // namespace dsim::test
