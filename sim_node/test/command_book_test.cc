// CommandBook and ValidateCommand on the thesis's scene (scenes/bench_25.yaml): objects 1..25
// and 13 constraints (indices 0..12). This node is node 1; node 2 is live, node 3 is not.
#include "sim_node/command_book.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "physics/scene.h"
#include "wire/wire.h"

namespace dsim {
namespace {

constexpr uint32_t kMe = 1;

Command Make(uint64_t id, uint32_t kind, uint64_t step = 0) {
  Command c;
  c.command_id(id);
  c.kind(kind);
  c.step(step);
  c.orientation({1.0, 0.0, 0.0, 0.0});
  return c;
}

std::vector<uint64_t> Ids(const std::vector<Command>& cs) {
  std::vector<uint64_t> ids;
  for (const Command& c : cs) ids.push_back(c.command_id());
  return ids;
}

class CommandValidation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_unique<SceneConfig>(LoadSceneFile(DSIM_SOURCE_DIR "/scenes/bench_25.yaml"));
    world_ = std::make_unique<World>(*scene_);
  }
  static void TearDownTestSuite() {
    world_.reset();
    scene_.reset();
  }

  // An add_object of a new object `id` with object 1's model, at rest above the pile.
  static Command Add(uint32_t id, uint32_t owner = 0) {
    Command c = Make(1000 + id, COMMAND_ADD_OBJECT);
    ObjectSpec spec = wire::ToObjectSpec(scene_->objects[0].description);
    spec.object_id(id);
    c.spec(spec);
    c.position({0.0, 0.0, 1.0});
    c.velocity({0.0, 0.0, 0.0});
    c.owner_node(owner);
    return c;
  }

  std::string Check(const Command& c) const {
    return ValidateCommand(c, *world_, kMe, live, arrived);
  }

  std::set<uint32_t> live_nodes{2};
  IsLiveNode live = [this](uint32_t id) { return live_nodes.count(id) > 0; };
  std::set<uint32_t> arrived;

  static std::unique_ptr<SceneConfig> scene_;
  static std::unique_ptr<World> world_;
};

std::unique_ptr<SceneConfig> CommandValidation::scene_;
std::unique_ptr<World> CommandValidation::world_;

TEST_F(CommandValidation, TheSceneIsTheOneTheseTestsCountOn) {
  EXPECT_GE(world_->IndexOf(25), 0);
  EXPECT_LT(world_->IndexOf(26), 0);
  EXPECT_EQ(world_->constraint_count(), 13);
}

TEST_F(CommandValidation, ApplyForceNeedsAKnownObject) {
  Command c = Make(1, COMMAND_APPLY_FORCE);
  c.object_id(4242);
  EXPECT_EQ(Check(c), "unknown object 4242");
  c.object_id(0);
  EXPECT_EQ(Check(c), "unknown object 0");
  c.object_id(5);
  EXPECT_EQ(Check(c), "");
}

TEST_F(CommandValidation, ApplyForceNeedsFiniteNumbersAndADurationUpToAnHour) {
  const std::string why = "apply_force needs finite force and point and a duration in [0, 3600] s";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Command c = Make(1, COMMAND_APPLY_FORCE);
  c.object_id(5);
  c.force({1.0, 2.0, 3.0});
  c.point({0.0, 0.0, 0.05});
  c.duration_s(0.5);
  EXPECT_EQ(Check(c), "");

  Command bad = c;
  bad.force({nan, 0.0, 0.0});
  EXPECT_EQ(Check(bad), why);
  bad = c;
  bad.force({0.0, 0.0, -inf});
  EXPECT_EQ(Check(bad), why);
  bad = c;
  bad.point({0.0, inf, 0.0});
  EXPECT_EQ(Check(bad), why);
  bad = c;
  bad.duration_s(nan);
  EXPECT_EQ(Check(bad), why);
  bad.duration_s(inf);
  EXPECT_EQ(Check(bad), why);
  bad.duration_s(-0.001);
  EXPECT_EQ(Check(bad), why);
  bad.duration_s(3600.001);
  EXPECT_EQ(Check(bad), why);
  // The bounds themselves are in.
  bad.duration_s(0.0);
  EXPECT_EQ(Check(bad), "");
  bad.duration_s(3600.0);
  EXPECT_EQ(Check(bad), "");
}

TEST_F(CommandValidation, RemoveObjectNeedsAKnownObject) {
  Command c = Make(1, COMMAND_REMOVE_OBJECT);
  c.object_id(26);
  EXPECT_EQ(Check(c), "unknown object 26");
  c.object_id(25);
  EXPECT_EQ(Check(c), "");
}

TEST_F(CommandValidation, DeleteConstraintNeedsAnIndexOfTheScene) {
  Command c = Make(1, COMMAND_DELETE_CONSTRAINT);
  c.constraint(13);
  EXPECT_EQ(Check(c), "unknown constraint 13; the scene has 13");
  c.constraint(4000000000u);
  EXPECT_EQ(Check(c), "unknown constraint 4000000000; the scene has 13");
  c.constraint(12);
  EXPECT_EQ(Check(c), "");
  c.constraint(0);
  EXPECT_EQ(Check(c), "");
}

TEST_F(CommandValidation, PauseAndResumeAreAlwaysValidAndOtherKindsAreNot) {
  EXPECT_EQ(Check(Make(1, COMMAND_PAUSE)), "");
  EXPECT_EQ(Check(Make(2, COMMAND_RESUME)), "");
  EXPECT_EQ(Check(Make(3, 77)), "unknown command kind 77");
  EXPECT_EQ(Check(Make(4, 0)), "unknown command kind 0");
}

TEST_F(CommandValidation, AddObjectNeedsANewIdOfOneOrMore) {
  EXPECT_EQ(Check(Add(100)), "");
  EXPECT_EQ(Check(Add(0)), "add_object needs a new object id >= 1, got 0");
  EXPECT_EQ(Check(Add(3)), "add_object needs a new object id >= 1, got 3");
}

TEST_F(CommandValidation, AddObjectOfAnObjectThatArrivedThroughItsOwnerIsThatObject) {
  arrived = {3};
  EXPECT_EQ(Check(Add(3)), "");
  // Another existing object is still a clash, and id 0 is never valid.
  EXPECT_EQ(Check(Add(4)), "add_object needs a new object id >= 1, got 4");
  arrived = {0};
  EXPECT_EQ(Check(Add(0)), "add_object needs a new object id >= 1, got 0");
}

TEST_F(CommandValidation, AddObjectNeedsAValidModel) {
  Command c = Add(100);
  c.spec().size({-1.0, 0.1, 0.1});
  const std::string why = Check(c);
  EXPECT_EQ(why.rfind("add_object: ", 0), 0u) << why;
  EXPECT_GT(why.size(), std::string("add_object: ").size());
}

TEST_F(CommandValidation, AddObjectNeedsAFiniteState) {
  const std::string why = "add_object needs a finite position, orientation and velocity";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Command c = Add(100);
  c.position({0.0, nan, 1.0});
  EXPECT_EQ(Check(c), why);
  c = Add(100);
  c.velocity({std::numeric_limits<double>::infinity(), 0.0, 0.0});
  EXPECT_EQ(Check(c), why);
  c = Add(100);
  c.orientation({nan, 0.0, 0.0, 0.0});
  EXPECT_EQ(Check(c), why);
}

TEST_F(CommandValidation, AddObjectNeedsAUnitQuaternionWithinOnePartInAThousand) {
  const std::string why = "add_object needs a unit orientation quaternion";
  Command c = Add(100);
  c.orientation({0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(Check(c), why);
  c.orientation({1.0, 0.0, 0.0, 0.1});  // norm 1.005
  EXPECT_EQ(Check(c), why);
  c.orientation({0.998, 0.0, 0.0, 0.0});  // norm 0.998
  EXPECT_EQ(Check(c), why);
  c.orientation({1.0005, 0.0, 0.0, 0.0});  // norm 1.0005: within the tolerance
  EXPECT_EQ(Check(c), "");
  const double h = std::sqrt(0.5);
  c.orientation({h, 0.0, h, 0.0});  // a quarter turn about y
  EXPECT_EQ(Check(c), "");
}

TEST_F(CommandValidation, AddObjectNeedsALiveOwner) {
  EXPECT_EQ(Check(Add(100, 0)), "");    // the lowest live node id, chosen by every node
  EXPECT_EQ(Check(Add(100, kMe)), "");  // this node, live or not in its own membership
  EXPECT_EQ(Check(Add(100, 2)), "");
  EXPECT_EQ(Check(Add(100, 3)), "add_object: owner node 3 is not a live node");
  live_nodes.clear();
  EXPECT_EQ(Check(Add(100, 2)), "add_object: owner node 2 is not a live node");
  EXPECT_EQ(Check(Add(100, kMe)), "");
  // Without a membership to ask, only this node and 0 are owners.
  EXPECT_EQ(ValidateCommand(Add(100, 2), *world_, kMe, nullptr, arrived),
            "add_object: owner node 2 is not a live node");
  EXPECT_EQ(ValidateCommand(Add(100, kMe), *world_, kMe, nullptr, arrived), "");
}

TEST(CommandBook, ASecondSampleOfAWritersCommandIsADuplicate) {
  CommandBook book;
  EXPECT_TRUE(book.Admit("01.0f.aa.bb|0.0.1.3", 7));
  EXPECT_FALSE(book.Admit("01.0f.aa.bb|0.0.1.3", 7));
  EXPECT_FALSE(book.Admit("01.0f.aa.bb|0.0.1.3", 7));
  // The same id from another writer, and another id from the same writer, are new.
  EXPECT_TRUE(book.Admit("01.0f.cc.dd|0.0.1.3", 7));
  EXPECT_TRUE(book.Admit("01.0f.aa.bb|0.0.1.3", 8));
  EXPECT_FALSE(book.Admit("01.0f.cc.dd|0.0.1.3", 7));
  EXPECT_EQ(book.remembered(), 3u);
}

TEST(CommandBook, RemembersAtMostItsCapacityForgettingTheOldestFirst) {
  CommandBook book(3);
  EXPECT_EQ(book.capacity(), 3u);
  EXPECT_TRUE(book.Admit("w", 1));
  EXPECT_TRUE(book.Admit("w", 2));
  EXPECT_TRUE(book.Admit("w", 3));
  EXPECT_EQ(book.remembered(), 3u);
  EXPECT_TRUE(book.Admit("w", 4));  // forgets 1
  EXPECT_EQ(book.remembered(), 3u);
  // A duplicate does not renew its pair: 2 is still the oldest.
  EXPECT_FALSE(book.Admit("w", 2));
  EXPECT_TRUE(book.Admit("w", 1));  // forgotten, so new again; forgets 2
  EXPECT_EQ(book.remembered(), 3u);
  EXPECT_FALSE(book.Admit("w", 3));
  EXPECT_FALSE(book.Admit("w", 4));
  EXPECT_FALSE(book.Admit("w", 1));
  EXPECT_TRUE(book.Admit("w", 2));
  EXPECT_THROW(CommandBook(0), std::invalid_argument);
}

TEST(CommandBook, ByDefaultRemembersTheLast65536Pairs) {
  CommandBook book;
  EXPECT_EQ(CommandBook::kRememberedCommands, 65536u);
  EXPECT_EQ(book.capacity(), 65536u);
  for (uint64_t id = 0; id < 65536; ++id) ASSERT_TRUE(book.Admit("foreign", id));
  EXPECT_EQ(book.remembered(), 65536u);
  EXPECT_FALSE(book.Admit("foreign", 0));  // all still remembered
  EXPECT_FALSE(book.Admit("foreign", 65535));
  EXPECT_TRUE(book.Admit("foreign", 65536));  // forgets 0
  EXPECT_EQ(book.remembered(), 65536u);
  EXPECT_TRUE(book.Admit("foreign", 0));  // new again; forgets 1
  EXPECT_TRUE(book.Admit("foreign", 1));  // forgets 2
  EXPECT_FALSE(book.Admit("foreign", 3));
  EXPECT_EQ(book.remembered(), 65536u);
}

TEST(CommandBook, CommandsAreDueAtTheirStepInArrivalOrder) {
  CommandBook book;
  book.Schedule(Make(1, COMMAND_PAUSE, 10));
  book.Schedule(Make(2, COMMAND_RESUME, 0));
  book.Schedule(Make(3, COMMAND_PAUSE, 5));
  book.Schedule(Make(4, COMMAND_RESUME, 10));
  book.Schedule(Make(5, COMMAND_PAUSE, 3));
  EXPECT_EQ(book.scheduled(), 5u);
  // At world step 3: step 0 (at once) and step 3.
  EXPECT_EQ(Ids(book.Due(3)), (std::vector<uint64_t>{2, 5}));
  EXPECT_EQ(book.scheduled(), 3u);
  EXPECT_TRUE(book.Due(3).empty());
  EXPECT_TRUE(book.Due(4).empty());
  EXPECT_EQ(Ids(book.Due(5)), (std::vector<uint64_t>{3}));
  EXPECT_TRUE(book.Due(9).empty());
  // Arrival order, not step order, among those due together.
  book.Schedule(Make(6, COMMAND_PAUSE, 7));
  EXPECT_EQ(Ids(book.Due(12)), (std::vector<uint64_t>{1, 4, 6}));
  EXPECT_EQ(book.scheduled(), 0u);
  EXPECT_TRUE(book.Due(100).empty());
}

TEST(CommandBook, ACommandOfAPastStepIsDueAtOnce) {
  CommandBook book;
  book.Schedule(Make(1, COMMAND_PAUSE, 2));
  book.Schedule(Make(2, COMMAND_PAUSE, 8));
  book.Schedule(Make(3, COMMAND_PAUSE, 0));
  EXPECT_EQ(Ids(book.Due(7)), (std::vector<uint64_t>{1, 3}));
  EXPECT_EQ(book.scheduled(), 1u);
  // Step 0 is due at step 0; a later step is not.
  CommandBook fresh;
  fresh.Schedule(Make(4, COMMAND_PAUSE, 0));
  fresh.Schedule(Make(5, COMMAND_PAUSE, 1));
  EXPECT_EQ(Ids(fresh.Due(0)), (std::vector<uint64_t>{4}));
  EXPECT_EQ(Ids(fresh.Due(1)), (std::vector<uint64_t>{5}));
}

TEST(CommandBook, DueKeepsTheCommandsWhole) {
  CommandBook book;
  Command c = Make(9, COMMAND_APPLY_FORCE, 4);
  c.object_id(5);
  c.force({1.0, 2.0, 3.0});
  c.duration_s(0.25);
  book.Schedule(c);
  const std::vector<Command> due = book.Due(4);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0], c);
}

TEST(CommandBook, AnAddIsDueWhileScheduledOrHeldForTheStepBoundary) {
  CommandBook book;
  Command add = Make(1, COMMAND_ADD_OBJECT, 10);
  add.spec().object_id(100);
  Command force = Make(2, COMMAND_APPLY_FORCE, 10);
  force.object_id(101);  // names object 101, but adds nothing
  book.Schedule(add);
  book.Schedule(force);
  EXPECT_TRUE(book.AddDue(100));
  EXPECT_FALSE(book.AddDue(101));
  EXPECT_FALSE(book.AddDue(0));

  const std::vector<Command> due = book.Due(10);
  ASSERT_EQ(due.size(), 2u);
  EXPECT_FALSE(book.AddDue(100));  // out of the book until the node holds it
  book.HoldAdd(due[0]);
  EXPECT_EQ(book.held_adds(), 1u);
  EXPECT_TRUE(book.AddDue(100));

  Command add2 = Make(3, COMMAND_ADD_OBJECT);
  add2.spec().object_id(102);
  book.HoldAdd(add2);
  const std::vector<Command> adds = book.TakeAdds();
  EXPECT_EQ(Ids(adds), (std::vector<uint64_t>{1, 3}));
  EXPECT_EQ(book.held_adds(), 0u);
  EXPECT_FALSE(book.AddDue(100));
  EXPECT_FALSE(book.AddDue(102));
  EXPECT_TRUE(book.TakeAdds().empty());
}

TEST(CommandBook, PausesAndResumes) {
  CommandBook book;
  EXPECT_FALSE(book.paused());
  book.Pause();
  EXPECT_TRUE(book.paused());
  book.Pause();
  EXPECT_TRUE(book.paused());
  book.Resume();
  EXPECT_FALSE(book.paused());
  book.Resume();
  EXPECT_FALSE(book.paused());
}

TEST(CommandBook, CountsTheCommandsAppliedByKindName) {
  EXPECT_STREQ(CommandKindName(COMMAND_ADD_OBJECT), "add_object");
  EXPECT_STREQ(CommandKindName(COMMAND_APPLY_FORCE), "apply_force");
  EXPECT_STREQ(CommandKindName(COMMAND_REMOVE_OBJECT), "remove_object");
  EXPECT_STREQ(CommandKindName(COMMAND_DELETE_CONSTRAINT), "delete_constraint");
  EXPECT_STREQ(CommandKindName(COMMAND_PAUSE), "pause");
  EXPECT_STREQ(CommandKindName(COMMAND_RESUME), "resume");
  EXPECT_STREQ(CommandKindName(77), "");

  CommandBook book;
  EXPECT_TRUE(book.applied().empty());
  EXPECT_EQ(book.Applied("apply_force"), 0);
  book.Count(COMMAND_APPLY_FORCE);
  book.Count(COMMAND_APPLY_FORCE);
  book.Count(COMMAND_ADD_OBJECT);
  book.Count(COMMAND_PAUSE);
  book.Count(COMMAND_RESUME);
  book.Count(COMMAND_PAUSE);
  book.Count(COMMAND_REMOVE_OBJECT);
  book.Count(COMMAND_DELETE_CONSTRAINT);
  book.Count(77);  // not a kind: not counted
  EXPECT_EQ(book.Applied("apply_force"), 2);
  EXPECT_EQ(book.Applied("add_object"), 1);
  EXPECT_EQ(book.Applied("pause"), 2);
  EXPECT_EQ(book.Applied("resume"), 1);
  EXPECT_EQ(book.Applied("remove_object"), 1);
  EXPECT_EQ(book.Applied("delete_constraint"), 1);
  EXPECT_EQ(book.Applied("unknown"), 0);
  const std::map<std::string, int64_t> want{{"add_object", 1},        {"apply_force", 2},
                                            {"delete_constraint", 1}, {"pause", 2},
                                            {"remove_object", 1},     {"resume", 1}};
  EXPECT_EQ(book.applied(), want);
}

// The node's round: a sample admitted once, validated, scheduled, then applied when due.
TEST_F(CommandValidation, TheNodesRoundOverABook) {
  CommandBook book;
  std::vector<Command> rejected;
  auto take = [&](const std::string& writer, const Command& c) {
    if (!book.Admit(writer, c.command_id())) return;
    if (!Check(c).empty()) {
      rejected.push_back(c);
      return;
    }
    book.Schedule(c);
  };
  Command force = Make(1, COMMAND_APPLY_FORCE, 20);
  force.object_id(5);
  take("w", force);
  take("w", force);  // a duplicate: not scheduled twice
  Command unknown = Make(2, COMMAND_REMOVE_OBJECT);
  unknown.object_id(4242);
  take("w", unknown);
  Command add = Add(100);
  add.step(20);
  take("w", add);
  EXPECT_EQ(Ids(rejected), (std::vector<uint64_t>{2}));
  EXPECT_EQ(book.scheduled(), 2u);
  EXPECT_TRUE(book.AddDue(100));
  EXPECT_TRUE(book.Due(19).empty());
  for (const Command& c : book.Due(20)) {
    if (c.kind() == COMMAND_ADD_OBJECT) {
      book.HoldAdd(c);
    } else {
      book.Count(c.kind());
    }
  }
  EXPECT_EQ(book.Applied("apply_force"), 1);
  EXPECT_TRUE(book.AddDue(100));
  for (const Command& c : book.TakeAdds()) book.Count(c.kind());
  EXPECT_EQ(book.Applied("add_object"), 1);
  EXPECT_FALSE(book.AddDue(100));
}

}  // namespace
}  // namespace dsim
