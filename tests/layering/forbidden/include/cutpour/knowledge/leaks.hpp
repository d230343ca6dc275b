#pragma once
// Forbidden twice: a public header includes a private module's header and a private
// third-party header. Allowed: the standard library, Eigen, the module below it.
#include <string>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "cutpour/geometry/pose.hpp"
#include "cutpour/yaml/yaml_input.hpp"
