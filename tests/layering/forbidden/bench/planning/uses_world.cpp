// Forbidden: the planning benchmark links the planning library alone, not the world.
#include "cutpour/errors.hpp"
#include "cutpour/planning/arm_planner.hpp"
#include "cutpour/world/world.hpp"
