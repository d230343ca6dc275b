// Forbidden: a test of geometry uses the world, which geometry may not.
#include "cutpour/geometry/pose.hpp"
#include "cutpour/world/world.hpp"
