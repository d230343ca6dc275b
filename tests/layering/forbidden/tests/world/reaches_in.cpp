// Forbidden: a test includes a module's sources. Allowed: its own helper.
#include "../../src/world/world_impl.hpp"
#include "world_fixture.hpp"
