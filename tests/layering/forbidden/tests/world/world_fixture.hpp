#pragma once
// Allowed: a test helper of the world's tests uses the world.
#include "cutpour/world/world.hpp"
