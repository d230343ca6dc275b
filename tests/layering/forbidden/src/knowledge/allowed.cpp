// Allowed: a module's sources use its private dependency and the modules below it.
#include "cutpour/errors.hpp"
#include "cutpour/geometry/pose.hpp"
#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/yaml/yaml_input.hpp"

#include <yaml-cpp/yaml.h>
