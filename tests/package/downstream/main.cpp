// Resolves the bread cutting in the sink scene with the installed library and data: prints the
// data directory and the number of alternatives.
#include <iostream>

#include "cutpour/designators/parse.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "cutpour/world/world_files.hpp"

int main() {
  using namespace cutpour;
  WorldFiles files;
  files.scene = data_dir() + "/scenes/cut-bread-sink.yaml";
  const World world = load_world(files);
  const auto alternatives = resolve(
      parse_designator("(an action (type cutting) (object (an object (type bread))))"), world);
  std::cout << "data " << data_dir() << "\nalternatives " << alternatives.size() << "\n";
  return alternatives.empty() ? 1 : 0;
}
