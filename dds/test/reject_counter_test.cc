#include "dds/reject_counter.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <sstream>

namespace dsim::dds {
namespace {

// The default logger writes into `out` while it lives.
class CaptureLog {
 public:
  explicit CaptureLog(std::ostringstream& out) : previous_(spdlog::default_logger()) {
    auto logger = std::make_shared<spdlog::logger>(
        "capture", std::make_shared<spdlog::sinks::ostream_sink_mt>(out));
    logger->set_pattern("%v");
    spdlog::set_default_logger(logger);
  }
  ~CaptureLog() { spdlog::set_default_logger(previous_); }

 private:
  std::shared_ptr<spdlog::logger> previous_;
};

TEST(RejectCounter, LogsTheFirstOfEachKindAndCountsEveryOne) {
  std::ostringstream log;
  RejectCounter rejected("sim_node 3");
  {
    CaptureLog capture(log);
    rejected.Reject("ModalState.invalid", "object 4: non-finite position");
    rejected.Reject("ModalState.invalid", "object 5: non-finite position");
    rejected.Reject("Command.invalid", "no such object 99");
    rejected.Reject("ModalState.invalid", "object 4: non-finite position");
    rejected.Reject("unknown kind 7");
  }
  EXPECT_EQ(log.str(),
            "sim_node 3: rejected ModalState.invalid (object 4: non-finite position); further ones "
            "are counted\n"
            "sim_node 3: rejected Command.invalid (no such object 99); further ones are counted\n"
            "sim_node 3: rejected unknown kind 7; further ones are counted\n");
  const std::map<std::string, int64_t> expected = {
      {"ModalState.invalid", 3}, {"Command.invalid", 1}, {"unknown kind 7", 1}};
  EXPECT_EQ(rejected.counts(), expected);
  EXPECT_EQ(rejected.count("ModalState.invalid"), 3);
  EXPECT_EQ(rejected.count("Ownership.invalid"), 0);
  EXPECT_EQ(rejected.total(), 5);
  // Asking for a kind that never came adds none.
  EXPECT_EQ(rejected.counts().size(), 3u);
}

TEST(RejectCounter, StartsEmpty) {
  const RejectCounter rejected("render_node");
  EXPECT_TRUE(rejected.counts().empty());
  EXPECT_EQ(rejected.total(), 0);
}

}  // namespace
}  // namespace dsim::dds
