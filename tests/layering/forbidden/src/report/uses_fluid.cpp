// Forbidden: report reaches fluid only through plans, which uses it privately. Allowed: plans
// and its public dependencies.
#include "cutpour/fluid/fluid.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/world/world.hpp"
