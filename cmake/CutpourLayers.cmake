# The layers of cutpour (docs/concepts.md), in one place: the modules, lowest first, and what
# each one uses. CMakeLists.txt builds one library per module from this table (cutpour_<module>
# linking cutpour_<dependency> for each entry), and cmake/check_layers.cmake checks every
# `#include "cutpour/<module>/..."` of src/, include/, apps/, bench/, fuzz/ and tests/ against
# it (the `layering` test).
#
# A module's sources are src/<module>/*.cpp, its public headers include/cutpour/<module>/*.hpp;
# `core` is the top-level src/*.cpp and include/cutpour/*.hpp. A module may include the
# headers of the modules it depends on (CUTPOUR_DEPS_<module> and
# CUTPOUR_PRIVATE_DEPS_<module>) and of their public dependencies, down the table, and no
# others: what a module uses privately is not its users' to include. Each dependency must come
# before it in CUTPOUR_MODULES, so there are no cycles. Private modules
# (CUTPOUR_PRIVATE_MODULES) keep their headers in src/<module>/include/ (not installed) and may
# be used by the sources of a module only (CUTPOUR_PRIVATE_DEPS_<module>), never by a public
# header.

set(CUTPOUR_MODULES
  core          # errors, text files, progress, the data directory
  geometry      # poses, frames, boxes
  log           # the episode log (JSON lines)
  yaml          # strict YAML reading (private: yaml-cpp stays out of public headers)
  fluid         # the position-based liquid
  planning      # collision-free paths on OMPL
  render        # headless rendering, PNG, glTF
  robot         # URDF model, FK, IK, arm motions
  knowledge     # object types and manipulation knowledge
  world         # the world model and state, the Bullet kitchen, scenes
  designators   # the description language
  trajectories  # work frames, cut and pour geometry
  reasoning     # grounding into ranked, explained alternatives
  plans         # robot interface, plans, recovery, verdicts
  report        # the demo, tasks, campaigns, replay, pictures, the report page
)
set(CUTPOUR_PRIVATE_MODULES yaml)

set(CUTPOUR_DEPS_core)
set(CUTPOUR_DEPS_geometry core)
set(CUTPOUR_DEPS_log core)
set(CUTPOUR_DEPS_yaml core geometry)
set(CUTPOUR_DEPS_fluid core geometry)
set(CUTPOUR_DEPS_planning core)
set(CUTPOUR_DEPS_render core geometry)
set(CUTPOUR_DEPS_robot core geometry)
set(CUTPOUR_DEPS_knowledge core geometry)
set(CUTPOUR_PRIVATE_DEPS_knowledge yaml)
set(CUTPOUR_DEPS_world core geometry robot knowledge)
set(CUTPOUR_PRIVATE_DEPS_world yaml fluid)
set(CUTPOUR_DEPS_designators core knowledge)
set(CUTPOUR_DEPS_trajectories core geometry robot)
set(CUTPOUR_DEPS_reasoning core designators knowledge trajectories world)
set(CUTPOUR_PRIVATE_DEPS_reasoning fluid)
set(CUTPOUR_DEPS_plans core designators geometry log reasoning robot world)
set(CUTPOUR_PRIVATE_DEPS_plans yaml fluid planning)
set(CUTPOUR_DEPS_report core designators knowledge log plans render robot world)
set(CUTPOUR_PRIVATE_DEPS_report yaml)

# The rest of the tree is no module but is checked too: what the programs, benchmarks, fuzzers
# and tests may include of cutpour, as "<path prefix>=<uses>" (the longest prefix that a file's
# path, relative to the tree, starts with applies). <uses> is `public`, every public module
# (not the private ones, whose headers are not installed), or modules separated by spaces
# (with what they use). tests/<module>/ needs no entry: a module's tests may include what the
# module may, and the module; a test helper of another module's tests ("world/world_fixture.hpp"
# of tests/world/) only if the module may use that one. No such file includes a module's
# sources (a path with src/). tests/layering/ (the checker's own bad examples) is not checked.
set(CUTPOUR_CLIENTS
  "apps/=public"              # the program (cutpour_lib and the benchmarks)
  "bench/=public"             # the benchmarks the program runs (cutpour_bench), micro_bench
  "bench/planning/=planning"  # cutpour_planning_bench: the planning library alone
  "bench/render/=render"      # cutpour_render_bench: rendering alone
  "bench/pour_bench=fluid"    # cutpour_pour_bench_lib and its program: the fluid alone
  "fuzz/=public"              # the fuzz targets (cutpour_lib)
  "tests/=public"             # end to end (e2e/), the package's downstream program, helpers
)

# Third-party headers that public headers (include/) may include: the public dependencies of
# the package. Everything else (yaml-cpp, Bullet, OMPL, urdfdom, OSMesa, libpng, tinygltf, KDL)
# stays in sources or private headers.
set(CUTPOUR_PUBLIC_THIRD_PARTY_PREFIXES "Eigen/" "fmt/" "nlohmann/")

# The modules whose headers `module` may include, into `out`: its dependencies (public and
# private) and, through each, that one's public dependencies, down the table.
function(cutpour_layer_visible module out)
  set(visible)
  foreach(dep IN LISTS CUTPOUR_DEPS_${module} CUTPOUR_PRIVATE_DEPS_${module})
    cutpour_layer_public_closure(${dep} below)
    list(APPEND visible ${dep} ${below})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set(${out} ${visible} PARENT_SCOPE)
endfunction()

# The modules that `module` uses through its public dependencies, directly or down the table.
function(cutpour_layer_public_closure module out)
  set(closure)
  foreach(dep IN LISTS CUTPOUR_DEPS_${module})
    cutpour_layer_public_closure(${dep} below)
    list(APPEND closure ${dep} ${below})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set(${out} ${closure} PARENT_SCOPE)
endfunction()

# The modules that `module` uses, directly or through others (public and private edges),
# into `out`. Fails on a module not in the table or a dependency that does not come first.
function(cutpour_layer_closure module out)
  list(FIND CUTPOUR_MODULES "${module}" position)
  if(position LESS 0)
    message(FATAL_ERROR "layers: '${module}' is not a module of cmake/CutpourLayers.cmake")
  endif()
  set(closure)
  foreach(dep IN LISTS CUTPOUR_DEPS_${module} CUTPOUR_PRIVATE_DEPS_${module})
    list(FIND CUTPOUR_MODULES "${dep}" dep_position)
    if(dep_position LESS 0 OR NOT dep_position LESS position)
      message(FATAL_ERROR
        "layers: ${module} depends on '${dep}', which is not a module below it")
    endif()
    cutpour_layer_closure(${dep} below)
    list(APPEND closure ${dep} ${below})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set(${out} ${closure} PARENT_SCOPE)
endfunction()
