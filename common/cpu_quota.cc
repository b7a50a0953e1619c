#include "common/cpu_quota.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/cpu_clock.h"

namespace dsim {
namespace {

int OpenRead(const std::string& path) { return ::open(path.c_str(), O_RDONLY | O_CLOEXEC); }

// The file's contents from its start (a cgroup file is regenerated on each read).
std::string ReadFd(int fd) {
  if (fd < 0) return {};
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return {};
  buf[n] = '\0';
  return buf;
}

bool HasController(const std::string& list, const std::string& name) {
  std::stringstream ss(list);
  std::string c;
  while (std::getline(ss, c, ',')) {
    if (c == name) return true;
  }
  return false;
}

}  // namespace

CpuQuota::CpuQuota(const std::string& root, const std::string& self_cgroup) {
  std::ifstream in(self_cgroup);
  std::string line, v2_path, cpu_path, cpuacct_path, cpu_dir, cpuacct_dir;
  bool have_v2 = false, have_cpu = false, have_cpuacct = false;
  while (std::getline(in, line)) {
    // "hierarchy-id:controller-list:path"
    const size_t a = line.find(':'), b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
    if (line.compare(0, a, "0") == 0 && controllers.empty()) {
      have_v2 = true;
      v2_path = path;
    } else if (HasController(controllers, "cpu")) {
      have_cpu = true;
      cpu_path = path;
      cpu_dir = controllers;
    }
    if (HasController(controllers, "cpuacct")) {
      have_cpuacct = true;
      cpuacct_path = path;
      cpuacct_dir = controllers;
    }
  }
  if (have_cpu) {
    // v1: the hierarchy is mounted under its controller list ("cpu,cpuacct") or "cpu".
    for (const std::string& dir : {root + "/" + cpu_dir + cpu_path, root + "/cpu" + cpu_path}) {
      quota_fd_ = OpenRead(dir + "/cpu.cfs_quota_us");
      period_fd_ = OpenRead(dir + "/cpu.cfs_period_us");
      if (quota_fd_ >= 0 && period_fd_ >= 0) {
        description_ = "cgroup v1 " + dir;
        break;
      }
      if (quota_fd_ >= 0) ::close(quota_fd_);
      if (period_fd_ >= 0) ::close(period_fd_);
      quota_fd_ = period_fd_ = -1;
    }
    // The root cpuacct group's usage is the whole machine's: no use as the group's.
    if (quota_fd_ >= 0 && have_cpuacct && cpuacct_path != "/") {
      for (const std::string& dir :
           {root + "/" + cpuacct_dir + cpuacct_path, root + "/cpuacct" + cpuacct_path}) {
        usage_fd_ = OpenRead(dir + "/cpuacct.usage");
        if (usage_fd_ >= 0) {
          description_ += " (usage: " + dir + "/cpuacct.usage)";
          break;
        }
      }
    }
  } else if (have_v2) {
    const std::string dir = root + v2_path;
    quota_fd_ = OpenRead(dir + "/cpu.max");
    if (quota_fd_ >= 0) {
      v2_ = true;
      description_ = "cgroup v2 " + dir;
      if (v2_path != "/") usage_fd_ = OpenRead(dir + "/cpu.stat");
      if (usage_fd_ >= 0) description_ += " (usage: cpu.stat)";
    }
  }
  if (quota_fd_ >= 0 && usage_fd_ < 0) description_ += " (usage: this process only)";
  if (quota_fd_ < 0) description_ = "no CPU cgroup quota readable";
}

CpuQuota::~CpuQuota() {
  for (int fd : {quota_fd_, period_fd_, usage_fd_}) {
    if (fd >= 0) ::close(fd);
  }
}

double CpuQuota::Share() const {
  if (quota_fd_ < 0) return 0;
  double quota = 0, period = 0;
  if (v2_) {
    // "max 100000" (no quota) or "50000 100000"
    const std::string text = ReadFd(quota_fd_);
    if (text.compare(0, 3, "max") == 0 ||
        std::sscanf(text.c_str(), "%lf %lf", &quota, &period) != 2)
      return 0;
  } else {
    if (std::sscanf(ReadFd(quota_fd_).c_str(), "%lf", &quota) != 1 ||
        std::sscanf(ReadFd(period_fd_).c_str(), "%lf", &period) != 1)
      return 0;
  }
  return quota > 0 && period > 0 ? quota / period : 0;  // v1 -1: no quota
}

double CpuQuota::GroupCpuS() const {
  if (usage_fd_ >= 0) {
    const std::string text = ReadFd(usage_fd_);
    if (v2_) {
      unsigned long long us = 0;
      const char* at = std::strstr(text.c_str(), "usage_usec ");
      if (at && std::sscanf(at, "usage_usec %llu", &us) == 1) return 1e-6 * static_cast<double>(us);
    } else {
      unsigned long long ns = 0;
      if (std::sscanf(text.c_str(), "%llu", &ns) == 1) return 1e-9 * static_cast<double>(ns);
    }
    return -1;
  }
  return ProcessCpuS();
}

}  // namespace dsim
