// The whole-world verdict itself: worlds broken on purpose must turn it to failure.
#include "cutpour/plans/verdict.hpp"

#include <gtest/gtest.h>

#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::load_scene;

ObjectState object(const std::string& name, const Vec3& at, const std::string& on) {
  ObjectState o;
  o.name = name;
  o.type = "cup";
  o.pose = make_pose(at);
  o.size = Vec3(0.08, 0.08, 0.09);
  o.supported_by = on;
  return o;
}

std::vector<std::string> rules_broken(const std::vector<Violation>& v) {
  std::vector<std::string> out;
  for (const Violation& x : v) out.push_back(x.object + ":" + x.rule);
  return out;
}

using Rules = std::vector<std::string>;

TEST(Verdict, AnUntouchedWorldBreaksNoRule) {
  const std::vector<ObjectState> w{object("a", {1, 0, 0.9}, "counter"),
                                   object("b", {0, 0, 0.05}, "floor")};  // there from the start
  EXPECT_TRUE(judge_world(w, w, {}).empty());
}

TEST(Verdict, EachRuleIsItsOwnViolation) {
  const std::vector<ObjectState> start{
      object("pushed", {1, 0, 0.9}, "counter"), object("fallen", {1, 1, 0.9}, "counter"),
      object("turned", {1, 2, 0.9}, "counter"), object("knife", {1, 3, 0.9}, "counter"),
      object("food", {1, 4, 0.9}, "counter"),   object("gone", {1, 5, 0.9}, "counter"),
      object("cup", {1, 6, 0.9}, "counter")};
  std::vector<ObjectState> end = start;
  end[0].pose.translation().x() += 0.011;  // 1.1 cm
  end[1].pose = make_pose(Vec3(1.5, 1, 0.05)), end[1].supported_by = "floor";
  end[2].pose.linear() = Eigen::AngleAxisd(6 * M_PI / 180, Vec3::UnitZ()).toRotationMatrix();
  end[3].pose.linear() = Eigen::AngleAxisd(10 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  end[4].pose.translation().y() += 0.02;
  end.erase(end.begin() + 5);
  end.back().held_by = Arm::Left;  // "cup" ends in the left hand
  ObjectRoles roles;
  roles.returned = {"knife"};
  roles.food = "food";
  const auto v = judge_world(start, end, roles, {{"pushed", "during park-arms, touched by x"}});
  EXPECT_EQ(rules_broken(v),
            (Rules{"pushed:moved", "fallen:on-floor", "turned:moved", "knife:not-upright",
                   "food:food-moved", "gone:vanished", "cup:still-held"}));
  EXPECT_NE(v[0].detail.find("moved 0.011 m"), std::string::npos) << v[0].detail;
  EXPECT_NE(v[0].detail.find("during park-arms, touched by x"), std::string::npos);
  EXPECT_NEAR(v[2].turned_deg, 6.0, 1e-6);
}

TEST(Verdict, WhatMustBeHeldMustBeInThatHand) {
  const std::vector<ObjectState> start{object("cup", {1, 0, 0.9}, "counter")};
  std::vector<ObjectState> end = start;
  end[0].held_by = Arm::Right;
  ObjectRoles roles;
  roles.held = {{"cup", Arm::Left}};
  EXPECT_EQ(rules_broken(judge_world(start, end, roles)), Rules{"cup:not-held"});
  roles.held = {{"cup", Arm::Right}};
  EXPECT_TRUE(judge_world(start, end, roles).empty());
}

TEST(Verdict, FoodTheRobotLaidDownTurnedIsJudgedFromWhereItWasLaid) {
  const std::vector<ObjectState> start{object("food", {1, 0, 0.9}, "board")};
  std::vector<ObjectState> end = start;
  end[0].pose.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  ObjectRoles roles;
  roles.food = "food";
  EXPECT_EQ(rules_broken(judge_world(start, end, roles)), Rules{"food:food-moved"});
  roles.food_laid = end[0].pose;
  EXPECT_TRUE(judge_world(start, end, roles).empty());
  end[0].pose.translation().y() += 0.02;  // it slid from there while it was cut
  EXPECT_EQ(rules_broken(judge_world(start, end, roles)), Rules{"food:food-moved"});
}

TEST(Verdict, ARealWorldBrokenOnPurposeFailsIt) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  const std::vector<ObjectState> start = w.objects();
  EXPECT_TRUE(judge_world(start, w.objects(), {}).empty());
  // The loaf knocked off the counter, as the old park motion did.
  w.set_object_pose("bread-1", make_pose(Vec3(0.9, 1.6, 0.5)));
  w.settle(2.0);
  const auto v = judge_world(start, w.objects(), {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].object, "bread-1");
  EXPECT_EQ(v[0].rule, "on-floor");
  EXPECT_GT(v[0].moved_m, 0.4);
}

}  // namespace
}  // namespace cutpour
