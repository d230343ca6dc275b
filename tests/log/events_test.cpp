// Every kind of event is written and read back by the same code (events.hpp).
#include "cutpour/log/events.hpp"

#include <gtest/gtest.h>

namespace cutpour {
namespace {

using namespace events;

/// `e` written into a log and read back from its record: the same record again.
template <class E>
void expect_round_trip(const E& e) {
  EpisodeLog log;
  write(log, 1.5, e);
  const json& r = log.records().back();
  EXPECT_EQ(r["kind"], E::kind);
  const std::optional<E> back = read<E>(r);
  ASSERT_TRUE(back.has_value()) << r.dump();
  EpisodeLog again;
  write(again, 1.5, *back);
  EXPECT_EQ(again.records().back(), r) << r.dump();
}

TEST(Events, EveryKindIsWrittenAndReadBack) {
  expect_round_trip(ActionStart{"(an action (type parking))", 7});
  expect_round_trip(AlternativeChosen{2, json{{"tool", "big-knife-1"}}});
  expect_round_trip(ActionEnd{false, "object-unreachable", json{{"ok", false}}});
  expect_round_trip(Recovery{.recovery = "food turned",
                             .object = "bread-1",
                             .pose = std::vector<double>{1, 2, 3, 0, 0, 0, 1}});
  expect_round_trip(Recovery{.recovery = "retry the motion", .motion = "grasp", .attempt = 2});
  expect_round_trip(FailureRecord{"perception-object-not-found", "none seen", "recovery", 3});
  expect_round_trip(PlacementChosen{{0.7, 0.6, 0, 0, 0, 0, 1}, 0.3, 1, 17, true});
  expect_round_trip(KnifeInHand{0.0012});
  expect_round_trip(Slice{3, true, "bread-1", 0.0004, 0, std::string("bread-1-slice-3")});
  expect_round_trip(Slice{4, false, "", 0.02, 0.01, std::nullopt});
  expect_round_trip(Poured{61.5, std::nullopt, 247.5});
  expect_round_trip(TiltLimited{88.2, "collides"});
  expect_round_trip(PourOnset{52.1});
  expect_round_trip(
      Verdict{.violations = std::vector<std::string>{"cup-1 moved"}, .outcome_shortfall = ""});
  expect_round_trip(Verdict{.judged = false});
  expect_round_trip(NoFurtherAlternative{3});
  expect_round_trip(TaskStep{2, "(an action (type parking))"});
  expect_round_trip(MoveArm{"slice-down", "right", 2, 40, "avoid-all", 1.25});
  expect_round_trip(MoveArm{"slice-down", "right", 2});
  expect_round_trip(MoveArms{"slicing", {1, 0}, 12, "avoid-all", 0.5});
  expect_round_trip(MoveArmsInSequence{"slicing"});
  expect_round_trip(ParkArms{"both", 120});
  expect_round_trip(OpenGripper{"left", 0.09});
  expect_round_trip(CloseGripper{"left", "cup-1", 0.071, 50});
  expect_round_trip(MoveTorso{0.3});
  expect_round_trip(LookAt{{1.4, 0.6, 0.9}, true});
  expect_round_trip(MoveBase{0.7, 0.6, 1.57, std::vector<std::vector<double>>{{1, 2}, {3, 4}}});
  expect_round_trip(Detected{{"cup-1", "cup-2"}});
  expect_round_trip(Released{"right", "cup-1"});
  expect_round_trip(FaultRecord{"ik-failure", "grasp", "right", std::nullopt});
  expect_round_trip(Contact{"grasp", "r_gripper_palm_link", "cup-1"});
  expect_round_trip(Bodies{{"torso_lift_joint"}, {{"cup-1", "cup", "container", {0.08, 0.08, 0.1}}}});
  expect_round_trip(Sample{{0.7, 0.6, 0}, {0.3}, {{1.4, 0.6, 0.9, 0, 0, 0, 1}}});
}

TEST(Events, AListWithABadElementNamesTheElement) {
  const json r = {{"kind", "sample"}, {"base", {0.7, "x", 0}}, {"q", json::array()},
                  {"poses", json::array()}};
  try {
    read<Sample>(r);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "base is not a finite number: \"x\"");
  }
  const json b = {{"kind", "bodies"}, {"joints", {"a"}}, {"objects", {{{"name", "cup-1"}}}}};
  try {
    read<Bodies>(b);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("objects has no 'type'"), std::string::npos) << e.what();
  }
  const json unsigned_field = {{"kind", "action"}, {"event", "start"}, {"designator", "x"},
                               {"seed", -1}};
  EXPECT_THROW(read<ActionStart>(unsigned_field), InputError);  // a seed is not negative
}

TEST(Events, AnUnsetAngleIsNullAndAnUnsetOptionIsLeftOut) {
  const json p = to_json(Poured{std::nullopt, std::nullopt, 0});
  EXPECT_TRUE(p.contains("most_tilt_deg") && p["most_tilt_deg"].is_null());
  const json s = to_json(Slice{1, true, "bread-1", 0, 0, std::nullopt});
  EXPECT_FALSE(s.contains("slice"));
  EXPECT_EQ(s["event"], "slice");
}

TEST(Events, AnotherEventIsNotRead) {
  EXPECT_FALSE(read<Slice>(to_json(Poured{})).has_value());  // no kind: not a record of the log
  EpisodeLog log;
  write(log, 0, Poured{});
  EXPECT_FALSE(read<Slice>(log.records().back()).has_value());
  EXPECT_FALSE(read<MoveArm>(log.records().back()).has_value());
}

TEST(Events, AMalformedEventNamesTheFieldAndItsType) {
  const auto error = [](const json& r) {
    try {
      read<Slice>(r);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json r = {{"kind", "event"}, {"event", "slice"}, {"stroke", "two"}};
  EXPECT_EQ(error(r), "slice event without an integer 'stroke'");
  r = {{"kind", "event"},    {"event", "slice"},        {"stroke", 1},      {"knife_in_hand", true},
       {"piece", "bread-1"}, {"edge_over_bottom_m", 0}, {"uncovered_m", 0}, {"slice", 5}};
  EXPECT_EQ(error(r), "slice event without a string 'slice'");
  r.erase("slice");
  EXPECT_EQ(error(r), "no error");
  r.erase("piece");
  EXPECT_EQ(error(r), "slice event without a string 'piece'");
}

}  // namespace
}  // namespace cutpour
