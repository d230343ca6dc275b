#pragma once
// Checks of a cut on the objects of a world state, shared by the plans' and the demo's tests.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cutpour/world/world.hpp"

namespace cutpour::test {

inline const ObjectState& in(const std::vector<ObjectState>& world, const std::string& name) {
  for (const ObjectState& o : world)
    if (o.name == name) return o;
  throw std::runtime_error("no " + name);
}

/// `food` (as it lay at the start) was cut where it lay: its remainder (which keeps its name)
/// and `slices` slices (`<food>-slice-k`, new) rest on what the food rested on, each centre
/// within 1 cm of the food's box at the start (along, across and up).
inline void expect_cut_where_it_lay(const ObjectState& food, const std::vector<ObjectState>& end,
                                    int slices, const std::string& where) {
  int found = 0;
  bool remainder = false;
  for (const ObjectState& o : end) {
    if (o.name != food.name && !o.name.starts_with(food.name + "-slice-")) continue;
    if (o.name == food.name)
      remainder = true;
    else
      ++found;
    EXPECT_EQ(o.supported_by, food.supported_by) << where << ": " << o.name;
    EXPECT_FALSE(o.held_by) << where << ": " << o.name;
    const Vec3 c = food.pose.inverse() * o.pose.translation();
    for (int i = 0; i < 3; ++i)
      EXPECT_LE(std::abs(c[i]), food.size[i] / 2 + 0.01) << where << ": " << o.name << " " << i;
  }
  EXPECT_TRUE(remainder) << where;
  EXPECT_EQ(found, slices) << where;
}

}  // namespace cutpour::test
