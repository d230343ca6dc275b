// Forbidden: a test of robot uses the world's test helper (robot may not use the world).
#include "cutpour/robot/robot_model.hpp"
#include "world/world_fixture.hpp"
