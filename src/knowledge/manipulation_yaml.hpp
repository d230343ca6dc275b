#pragma once
/// Reading a knowledge type's `manipulation:` entry: private to the knowledge module, so that
/// no public header names a yaml-cpp type.
#include "cutpour/knowledge/manipulation.hpp"
#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {

/// Reads a `manipulation:` mapping; fields it omits keep the values of `inherited`.
/// @throws InputError "file:line: ..." naming the offending key or value.
Manipulation read_manipulation(const YamlInput& in, const YAML::Node& node,
                               const Manipulation& inherited);

}  // namespace cutpour
