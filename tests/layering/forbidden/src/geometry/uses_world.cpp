// Forbidden: geometry is below world, and there is no module nosuchmodule.
#include "cutpour/world/world.hpp"
#include "cutpour/nosuchmodule/x.hpp"
