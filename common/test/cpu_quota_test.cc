#include "common/cpu_quota.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace dsim {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

struct TempRoot {
  fs::path dir =
      fs::temp_directory_path() /
      ("dsim_cpu_quota_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempRoot() { fs::remove_all(dir); }
  ~TempRoot() { fs::remove_all(dir); }
};

TEST(CpuQuota, ReadsAVersion1QuotaAndTheCpuacctGroupsUsage) {
  TempRoot t;
  Write(t.dir / "self", "4:memory:/\n2:cpuacct:/node1\n1:cpu:/node1\n0::/\n");
  Write(t.dir / "cpu/node1/cpu.cfs_quota_us", "2500\n");
  Write(t.dir / "cpu/node1/cpu.cfs_period_us", "5000\n");
  Write(t.dir / "cpuacct/node1/cpuacct.usage", "1500000000\n");
  CpuQuota q(t.dir.string(), (t.dir / "self").string());
  EXPECT_DOUBLE_EQ(q.Share(), 0.5);
  EXPECT_DOUBLE_EQ(q.GroupCpuS(), 1.5);
  EXPECT_NE(q.description().find("cpuacct.usage"), std::string::npos) << q.description();
  // The quota is read again on each call: changed while the node runs, or removed (-1).
  Write(t.dir / "cpu/node1/cpu.cfs_quota_us", "1000\n");
  EXPECT_DOUBLE_EQ(q.Share(), 0.2);
  Write(t.dir / "cpu/node1/cpu.cfs_quota_us", "-1\n");
  EXPECT_EQ(q.Share(), 0.0);
}

TEST(CpuQuota, AVersion1GroupInTheRootCpuacctGroupCountsThisProcessOnly) {
  // The root cpuacct group's usage is the whole machine's.
  TempRoot t;
  Write(t.dir / "self", "2:cpuacct:/\n1:cpu:/node1\n");
  Write(t.dir / "cpu/node1/cpu.cfs_quota_us", "2500\n");
  Write(t.dir / "cpu/node1/cpu.cfs_period_us", "5000\n");
  Write(t.dir / "cpuacct/cpuacct.usage", "999000000000\n");
  CpuQuota q(t.dir.string(), (t.dir / "self").string());
  EXPECT_DOUBLE_EQ(q.Share(), 0.5);
  EXPECT_LT(q.GroupCpuS(), 100.0);  // this test's CPU time, not the machine's 999 s
  EXPECT_NE(q.description().find("this process only"), std::string::npos) << q.description();
}

TEST(CpuQuota, ReadsAVersion2QuotaAndUsage) {
  TempRoot t;
  Write(t.dir / "self", "0::/machines/node2\n");
  Write(t.dir / "machines/node2/cpu.max", "45000 100000\n");
  Write(t.dir / "machines/node2/cpu.stat", "usage_usec 2000000\nuser_usec 1500000\n");
  CpuQuota q(t.dir.string(), (t.dir / "self").string());
  EXPECT_DOUBLE_EQ(q.Share(), 0.45);
  EXPECT_DOUBLE_EQ(q.GroupCpuS(), 2.0);
  Write(t.dir / "machines/node2/cpu.max", "max 100000\n");
  EXPECT_EQ(q.Share(), 0.0);
}

TEST(CpuQuota, NoCgroupFileSystemMeansNoQuota) {
  TempRoot t;
  Write(t.dir / "self", "0::/somewhere\n");
  CpuQuota q(t.dir.string(), (t.dir / "self").string());
  EXPECT_EQ(q.Share(), 0.0);
  EXPECT_EQ(q.description(), "no CPU cgroup quota readable");
  CpuQuota missing(t.dir.string(), (t.dir / "no_such_file").string());
  EXPECT_EQ(missing.Share(), 0.0);
}

}  // namespace
}  // namespace dsim
