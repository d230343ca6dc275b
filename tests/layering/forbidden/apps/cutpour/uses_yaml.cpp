// Forbidden: the program uses the private module yaml. Allowed: any public module.
#include "cutpour/report/demo.hpp"
#include "cutpour/yaml/yaml_input.hpp"
