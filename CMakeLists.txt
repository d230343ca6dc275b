cmake_minimum_required(VERSION 3.25)
project(cutpour VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CUTPOUR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CUTPOUR_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# Debian's OMPL config defines variables, no targets (cmake/cutpourThirdParty.cmake makes one).
find_package(ompl REQUIRED)
# Bullet in double precision (the Debian package ships both builds).
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake)

set(CUTPOUR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CUTPOUR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(TinyGLTF REQUIRED)
# Imported targets for OMPL, Bullet and OSMesa, whose packages define none: the installed
# package finds them the same way (cutpourConfig.cmake), never by this machine's paths.
include(cmake/cutpourThirdParty.cmake)
if(CUTPOUR_THIRD_PARTY_ERROR)
  message(FATAL_ERROR "not found:${CUTPOUR_THIRD_PARTY_ERROR}")
endif()

# One static library per module, cutpour_<module>, linking the modules below it as
# cmake/CutpourLayers.cmake lists them (the `layering` test checks the includes against the same
# table). A module's sources are src/<module>/*.cpp (core: src/*.cpp), its public headers
# include/cutpour/<module>/.
include(cmake/CutpourLayers.cmake)
foreach(module IN LISTS CUTPOUR_MODULES)
  cutpour_layer_closure(${module} unused)  # fails on a cycle or an unknown module
  if(module STREQUAL "core")
    file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${module}/*.cpp)
  endif()
  add_library(cutpour_${module} STATIC ${sources})
  target_include_directories(cutpour_${module} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  if(module IN_LIST CUTPOUR_PRIVATE_MODULES)  # headers in src/<module>/include/, not installed
    target_include_directories(cutpour_${module} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/${module}/include>)
  endif()
  list(TRANSFORM CUTPOUR_DEPS_${module} PREPEND cutpour_ OUTPUT_VARIABLE deps)
  list(TRANSFORM CUTPOUR_PRIVATE_DEPS_${module} PREPEND cutpour_ OUTPUT_VARIABLE private_deps)
  target_link_libraries(cutpour_${module} PUBLIC ${deps} PRIVATE ${private_deps})
  target_compile_options(cutpour_${module} PRIVATE ${CUTPOUR_WARNINGS})
  set_target_properties(cutpour_${module} PROPERTIES EXPORT_NAME ${module}
    POSITION_INDEPENDENT_CODE ON)
endforeach()

# Third-party libraries, each where it is used. Eigen, fmt and nlohmann_json appear in public
# headers and come with core; all others stay private to their module.
target_link_libraries(cutpour_core PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
# The data directory is found at run time (src/paths.cpp, docs/concepts.md).
target_compile_definitions(cutpour_core PRIVATE
  CUTPOUR_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  CUTPOUR_BUILD_DIR="${PROJECT_BINARY_DIR}"
  CUTPOUR_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/cutpour/data"
  CUTPOUR_DATA_FROM_BIN="../share/cutpour/data")
target_link_libraries(cutpour_yaml PUBLIC yaml-cpp)  # private module: yaml-cpp stays inside
target_link_libraries(cutpour_planning PRIVATE cutpour_third_party::OMPL)
# Rendering (docs/render.md): offscreen OpenGL through OSMesa (llvmpipe), PNG through libpng,
# .glb through Debian's tinygltf library.
target_include_directories(cutpour_render SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(cutpour_render PRIVATE PkgConfig::CUTPOUR_OSMESA PNG::PNG
  TinyGLTF::TinyGLTF)
# urdfdom's parser and console_bridge (its messages), each by its package's target.
target_link_libraries(cutpour_robot PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge)
target_link_libraries(cutpour_world PRIVATE cutpour_third_party::Bullet)

# The library, cutpour::cutpour: every public module (the private ones come with their users).
add_library(cutpour_lib INTERFACE)
list(TRANSFORM CUTPOUR_MODULES PREPEND cutpour_ OUTPUT_VARIABLE CUTPOUR_MODULE_TARGETS)
if(CUTPOUR_SANITIZE)
  # The fluid's inner loops at -O2 under the sanitizers too (the sanitizer build is -O1): a
  # pour took 45 times as long as in the plain build.
  target_compile_options(cutpour_fluid PRIVATE -O2)
endif()
set(public_modules ${CUTPOUR_MODULES})
list(REMOVE_ITEM public_modules ${CUTPOUR_PRIVATE_MODULES})
list(TRANSFORM public_modules PREPEND cutpour_)
target_link_libraries(cutpour_lib INTERFACE ${public_modules})
set_target_properties(cutpour_lib PROPERTIES EXPORT_NAME cutpour)
add_library(cutpour::cutpour ALIAS cutpour_lib)

add_executable(cutpour_render_bench ${PROJECT_SOURCE_DIR}/bench/render/render_bench.cpp)
target_compile_options(cutpour_render_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_render_bench PRIVATE cutpour_render cutpour_bench_context)

# Benchmarks that compare against other libraries (KDL) live apart from the core.
file(GLOB CUTPOUR_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
list(FILTER CUTPOUR_BENCH_SOURCES EXCLUDE REGEX "/bench/(pour_bench|run_context)")
# What every benchmark prints with its numbers: the machine, the build and the date.
add_library(cutpour_bench_context STATIC ${PROJECT_SOURCE_DIR}/bench/run_context.cpp)
target_include_directories(cutpour_bench_context PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_compile_options(cutpour_bench_context PRIVATE ${CUTPOUR_WARNINGS})
target_compile_definitions(cutpour_bench_context PRIVATE CUTPOUR_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(cutpour_bench_context PUBLIC nlohmann_json::nlohmann_json)
add_library(cutpour_bench STATIC ${CUTPOUR_BENCH_SOURCES})
target_include_directories(cutpour_bench PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_include_directories(cutpour_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_options(cutpour_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_bench PUBLIC cutpour_lib cutpour_bench_context
  PRIVATE ${orocos_kdl_LIBRARIES})

file(GLOB CUTPOUR_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/cutpour/*.cpp)
add_executable(cutpour ${CUTPOUR_APP_SOURCES})
target_compile_options(cutpour PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour PRIVATE cutpour_lib cutpour_bench CLI11::CLI11)

# Micro benchmarks on Google Benchmark (IK, FK, resolve); bench/stats.hpp times the others.
find_package(benchmark REQUIRED)
add_executable(cutpour_micro_bench ${PROJECT_SOURCE_DIR}/bench/micro/micro_bench.cpp)
target_compile_options(cutpour_micro_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_micro_bench PRIVATE cutpour_lib benchmark::benchmark)

# The planning benchmark: JSON timings of the problems in tests/planning/problems.hpp.
add_executable(cutpour_planning_bench ${PROJECT_SOURCE_DIR}/bench/planning/planning_bench.cpp)
target_include_directories(cutpour_planning_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/planning)
target_compile_options(cutpour_planning_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_planning_bench PRIVATE cutpour_planning)


# The scripted pour benchmark of the fluid (bench/pour_bench.hpp) and its printer.
add_library(cutpour_pour_bench_lib STATIC ${PROJECT_SOURCE_DIR}/bench/pour_bench.cpp)
target_include_directories(cutpour_pour_bench_lib PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_compile_options(cutpour_pour_bench_lib PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_pour_bench_lib PUBLIC cutpour_fluid cutpour_bench_context)
add_executable(cutpour_pour_bench ${PROJECT_SOURCE_DIR}/bench/pour_bench_main.cpp)
target_compile_options(cutpour_pour_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_pour_bench PRIVATE cutpour_pour_bench_lib)

# The package (docs/concepts.md): find_package(cutpour CONFIG) gives cutpour::cutpour, the
# library (every module, cutpour::<module> each); the program is installed, not exported.
install(TARGETS ${CUTPOUR_MODULE_TARGETS} cutpour_lib EXPORT cutpourTargets)
install(TARGETS cutpour)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY data/ DESTINATION share/cutpour/data)
install(EXPORT cutpourTargets NAMESPACE cutpour:: DESTINATION lib/cmake/cutpour)
install(FILES cmake/cutpourThirdParty.cmake DESTINATION lib/cmake/cutpour)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/cutpourConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cutpourConfig.cmake INSTALL_DESTINATION lib/cmake/cutpour)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cutpourConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cutpourConfig.cmake
  ${PROJECT_BINARY_DIR}/cutpourConfigVersion.cmake DESTINATION lib/cmake/cutpour)

if(CUTPOUR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE CUTPOUR_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*_test.cpp)
  list(FILTER CUTPOUR_TEST_SOURCES EXCLUDE REGEX "/tests/(planning|render|fluid)/")
  add_executable(cutpour_tests ${CUTPOUR_TEST_SOURCES})
  target_include_directories(cutpour_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(cutpour_tests PRIVATE ${CUTPOUR_WARNINGS})
  target_compile_definitions(cutpour_tests PRIVATE
    CUTPOUR_BINARY="$<TARGET_FILE:cutpour>" CUTPOUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(cutpour_tests PRIVATE cutpour_lib cutpour_bench GTest::gtest GTest::gtest_main)
  add_dependencies(cutpour_tests cutpour)
  include(GoogleTest)
  gtest_discover_tests(cutpour_tests DISCOVERY_TIMEOUT 60)

  # The planning tests link the planning library alone.
  file(GLOB CUTPOUR_PLANNING_TEST_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/tests/planning/*_test.cpp)
  add_executable(cutpour_planning_tests ${CUTPOUR_PLANNING_TEST_SOURCES})
  target_include_directories(cutpour_planning_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/planning)
  target_compile_options(cutpour_planning_tests PRIVATE ${CUTPOUR_WARNINGS})
  target_link_libraries(cutpour_planning_tests PRIVATE cutpour_planning GTest::gtest
    GTest::gtest_main)
  gtest_discover_tests(cutpour_planning_tests DISCOVERY_TIMEOUT 60)
  # Rendering's tests link only the rendering library (and tinygltf, to read .glb files back).
  file(GLOB CUTPOUR_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/render/*_test.cpp)
  add_executable(cutpour_render_tests ${CUTPOUR_RENDER_TEST_SOURCES})
  target_compile_options(cutpour_render_tests PRIVATE ${CUTPOUR_WARNINGS})
  target_link_libraries(cutpour_render_tests PRIVATE cutpour_render TinyGLTF::TinyGLTF
    GTest::gtest GTest::gtest_main)
  gtest_discover_tests(cutpour_render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60)
  # The fluid's tests link only the fluid (and its pour scenario).
  file(GLOB CUTPOUR_FLUID_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fluid/*_test.cpp)
  add_executable(cutpour_fluid_tests ${CUTPOUR_FLUID_TEST_SOURCES})
  target_compile_options(cutpour_fluid_tests PRIVATE ${CUTPOUR_WARNINGS})
  target_link_libraries(cutpour_fluid_tests PRIVATE cutpour_fluid cutpour_pour_bench_lib
    GTest::gtest GTest::gtest_main)
  gtest_discover_tests(cutpour_fluid_tests DISCOVERY_TIMEOUT 60)

  # The layers (cmake/check_layers.cmake): the tree's includes follow the table, and the check
  # fails on tests/layering/forbidden/, which breaks each rule once.
  add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
    -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
  add_test(NAME layering.rejects_forbidden_includes COMMAND ${CMAKE_COMMAND}
    -DROOT=${PROJECT_SOURCE_DIR}/tests/layering/forbidden -DEXPECT_ERRORS=12
    -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
  # The micro benchmarks run (briefly), so that they keep building and working.
  add_test(NAME micro_bench COMMAND cutpour_micro_bench --benchmark_min_time=0.01)
  # The package: install, check that the exported targets name no path of this machine, copy
  # the prefix elsewhere and remove it, build a downstream program against the copy, run it
  # (tests/package/). Not in the sanitizer build: its instrumented libraries need the
  # downstream program built with the sanitizers too, and what the test checks (packaging) is
  # the same in the plain build.
  if(NOT CUTPOUR_SANITIZE AND NOT CUTPOUR_BUILD_FUZZERS)
    add_test(NAME package COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
      -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}/package-test
      -P ${PROJECT_SOURCE_DIR}/tests/package/run.cmake)
  endif()
endif()

# libFuzzer targets (fuzz/*_fuzz.cpp); configure with CXX=clang++-14.
option(CUTPOUR_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(CUTPOUR_BUILD_FUZZERS)
  # Coverage for the fuzzers in every module but the fluid: no fuzz target exercises the
  # solver, and its inner loops with coverage counters made a pour 45 times slower.
  foreach(target IN LISTS CUTPOUR_MODULE_TARGETS)
    if(NOT target STREQUAL "cutpour_fluid")
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
    endif()
  endforeach()
  file(GLOB CUTPOUR_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
  foreach(source ${CUTPOUR_FUZZ_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE ${CUTPOUR_WARNINGS} -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE cutpour_lib)
  endforeach()
endif()
