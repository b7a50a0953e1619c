// The process skeleton: what each exit path returns and says, and SIGINT/SIGTERM as a stop
// request.
#include "dds/process.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace dsim::dds {
namespace {

struct Argv {
  explicit Argv(std::vector<std::string> a) : args(std::move(a)) {
    for (auto& s : args) ptrs.push_back(s.data());
  }
  int argc() const { return static_cast<int>(ptrs.size()); }
  char** argv() { return ptrs.data(); }
  std::vector<std::string> args;
  std::vector<char*> ptrs;
};

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

TEST(Process, ParsesTheDdsFlagsBesideItsOwn) {
  Process p("dds_test_process", "a test process");
  int steps = 0;
  p.app().add_option("--steps", steps, "steps");
  Argv a({"x", "--steps", "7", "--domain", "12", "--peers", "127.0.0.1"});
  EXPECT_EQ(p.Parse(a.argc(), a.argv(), "sim_node"), std::nullopt);
  EXPECT_EQ(steps, 7);
  EXPECT_EQ(p.flags().domain, 12);
  EXPECT_EQ(p.flags().discovery().peers, std::vector<std::string>{"127.0.0.1"});
  EXPECT_TRUE(p.flags().identity.empty());
}

TEST(Process, BadFlagsAndAMissingIdentityAreUsageErrors) {
  {
    Process p("dds_test_flags", "a test process");
    Argv a({"x", "--domain", "300"});
    testing::internal::CaptureStderr();
    EXPECT_EQ(p.Parse(a.argc(), a.argv(), "sim_node"), kExitUsage);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err.rfind("dds_test_flags: --domain: ", 0), 0u) << err;
    EXPECT_NE(err.find("(see --help)\n"), std::string::npos) << err;
  }
  {
    Process p("dds_test_hint", "a test process");
    p.set_usage_hint("see dds_test_hint --help");
    Argv a({"x", "--no-such-flag"});
    testing::internal::CaptureStderr();
    EXPECT_EQ(p.Parse(a.argc(), a.argv(), "sim_node"), kExitUsage);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("(see dds_test_hint --help)\n"),
              std::string::npos);
  }
  {
    // A --security directory without this process's identity: the role and node id it looked for.
    const std::string dir = std::string(DSIM_BINARY_DIR) + "/test_tmp/dds_empty_security";
    std::filesystem::create_directories(dir);
    Process p("dds_test_security", "a test process");
    int node_id = 0;
    p.app().add_option("--node-id", node_id, "id");
    Argv a({"x", "--security", dir, "--node-id", "4"});
    testing::internal::CaptureStderr();
    EXPECT_EQ(p.Parse(a.argc(), a.argv(), "sim_node", [&] { return node_id; }), kExitUsage);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err.rfind("dds_test_security: --security " + dir + ": no identity sim_node_4 (", 0),
              0u)
        << err;
  }
  {
    Process p("dds_test_callback", "a test process");
    p.app().callback([] { throw CLI::ValidationError("one of --a or --b is required"); });
    Argv a({"x"});
    testing::internal::CaptureStderr();
    EXPECT_EQ(p.Parse(a.argc(), a.argv(), "sensor_source"), kExitUsage);
    EXPECT_EQ(testing::internal::GetCapturedStderr(),
              "dds_test_callback: one of --a or --b is required (see --help)\n");
  }
}

TEST(Process, HelpIsNotAnError) {
  Process p("dds_test_help", "a test process");
  Argv a({"x", "--help"});
  testing::internal::CaptureStdout();
  EXPECT_EQ(p.Parse(a.argc(), a.argv(), "sim_node"), kExitOk);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("--discovery-server"), std::string::npos) << out;
}

TEST(Process, ExceptionsOutOfTheBodyGetTheProcessesExitCodes) {
  Process p("dds_test_run", "a test process");
  EXPECT_EQ(p.Run([] { return 3; }, UsageIf<BadInput>), 3);
  testing::internal::CaptureStderr();
  EXPECT_EQ(p.Run([]() -> int { throw BadInput("scene.yaml:3: no objects"); },
                  UsageIf<BadInput, std::invalid_argument>),
            kExitUsage);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "dds_test_run: scene.yaml:3: no objects\n");
  EXPECT_EQ(p.Run([]() -> int { throw DdsError("creating a writer failed"); }, UsageIf<BadInput>),
            kExitFailure);
  EXPECT_EQ(p.Run([]() -> int { throw DdsError("creating a writer failed"); }, FailureIf<DdsError>),
            kExitFailure);
  EXPECT_EQ(p.Run([]() -> int { throw std::invalid_argument("cannot write --out"); },
                  FailureIf<DdsError>),
            kExitUsage);
  EXPECT_EQ(p.Usage("--leads needs at least one lead"), kExitUsage);
}

TEST(Process, SignalsRequestAStopWhileStopSignalsLives) {
  bool stopped = false;
  {
    StopSignals signals;
    EXPECT_FALSE(StopRequested());
    StopForwarder forward([&] { stopped = true; });
    std::raise(SIGTERM);
    EXPECT_TRUE(StopRequested());
  }  // the forwarder has called stop before it was joined, or does so now
  EXPECT_TRUE(stopped);
  struct sigaction now {};
  ::sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
  ::sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

// The shape RunNode expects of a node class: options with the DDS fields, Run() until Stop().
struct WaitingNodeOptions {
  int domain = -1;
  std::string qos_file;
  DiscoveryOptions discovery;
  int stopped_exit_code = 0;
};
WaitingNodeOptions g_seen;  // what the last WaitingNode was given

struct WaitingNode {
  using Options = WaitingNodeOptions;
  explicit WaitingNode(const Options& o) : options(o) {
    if (o.qos_file.empty()) throw DdsError("no --qos");
    g_seen = o;
  }
  int Run() {
    std::thread([] { std::raise(SIGINT); }).join();  // as a user's Ctrl-C while it runs
    while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return options.stopped_exit_code;
  }
  void Stop() { stop = true; }
  Options options;
  std::atomic<bool> stop{false};
};

TEST(Process, RunNodeGivesTheNodeTheDdsFlagsAndStopsItOnASignal) {
  Process p("dds_test_node", "a test process");
  const std::string qos = ResolveQosFile("");
  Argv a({"x", "--domain", "17", "--qos", qos, "--peers", "127.0.0.1,10.0.0.2"});
  ASSERT_EQ(p.Parse(a.argc(), a.argv(), "sim_node"), std::nullopt);
  WaitingNode::Options o;
  o.stopped_exit_code = 5;
  EXPECT_EQ(p.RunNode<WaitingNode>(o, FailureIf<DdsError>), 5);
  EXPECT_EQ(g_seen.domain, 17);
  EXPECT_EQ(g_seen.qos_file, qos);
  EXPECT_EQ(g_seen.discovery.peers, (std::vector<std::string>{"127.0.0.1", "10.0.0.2"}));
  struct sigaction now {};
  ::sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);  // after the node, a signal ends the process again
  // A node that cannot be built: its error, and the exit code the policy gives it.
  Process q("dds_test_node_bad", "a test process");
  Argv b({"x"});
  ASSERT_EQ(q.Parse(b.argc(), b.argv(), "sim_node"), std::nullopt);
  testing::internal::CaptureStderr();
  EXPECT_EQ(q.RunNode<WaitingNode>(WaitingNode::Options{}, FailureIf<DdsError>), kExitFailure);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "dds_test_node_bad: no --qos\n");
}

TEST(Process, AForwarderWithoutASignalCallsNothing) {
  StopSignals signals;
  bool stopped = false;
  {
    StopForwarder forward([&] { stopped = true; });
  }
  EXPECT_FALSE(stopped);
}

}  // namespace
}  // namespace dsim::dds
