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
# Debian's OMPL config defines variables, no targets. Its OMPL_LIBRARIES also lists boost's
# development symlinks (libboost_serialization.so, ...), which libompl-dev does not install;
# libompl.so names its own dependencies, so it is linked alone.
find_package(ompl REQUIRED)
find_library(CUTPOUR_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
# Bullet in double precision (the Debian package ships both builds).
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake)

set(CUTPOUR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CUTPOUR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Motion planning on OMPL (docs/planning.md): a library of its own that depends on neither the
# world nor Bullet, with OMPL kept out of its public headers.
file(GLOB CUTPOUR_PLANNING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/planning/*.cpp)
add_library(cutpour_planning STATIC ${CUTPOUR_PLANNING_SOURCES})
target_include_directories(cutpour_planning PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(cutpour_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_options(cutpour_planning PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_planning PUBLIC Eigen3::Eigen fmt::fmt PRIVATE ${CUTPOUR_OMPL_LIBRARY})
set_target_properties(cutpour_planning PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Rendering (docs/render.md): its own library so that it builds and tests apart from the rest.
# Offscreen OpenGL through OSMesa (llvmpipe), PNG through libpng, .glb through Debian's
# tinygltf library; it needs nothing of cutpour but the geometry and error headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(TinyGLTF REQUIRED)
file(GLOB CUTPOUR_RENDER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/render/*.cpp)
add_library(cutpour_render STATIC ${CUTPOUR_RENDER_SOURCES})
target_include_directories(cutpour_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(cutpour_render SYSTEM PRIVATE /usr/include/stb)
target_compile_options(cutpour_render PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_render PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE PkgConfig::OSMESA PNG::PNG TinyGLTF::TinyGLTF)
set_target_properties(cutpour_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(cutpour_render_bench ${PROJECT_SOURCE_DIR}/bench/render/render_bench.cpp)
target_compile_options(cutpour_render_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_render_bench PRIVATE cutpour_render)

# The position-based fluid (docs/fluid.md): its own library that needs only Eigen and fmt.
file(GLOB CUTPOUR_FLUID_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/fluid/*.cpp)
add_library(cutpour_fluid STATIC ${CUTPOUR_FLUID_SOURCES})
target_include_directories(cutpour_fluid PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_options(cutpour_fluid PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_fluid PUBLIC Eigen3::Eigen fmt::fmt)
set_target_properties(cutpour_fluid PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The library: every module's sources (src/<module>/*.cpp) but those with targets of their own.
file(GLOB_RECURSE CUTPOUR_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER CUTPOUR_SOURCES EXCLUDE REGEX "/src/(planning|render|fluid)/")
add_library(cutpour_lib STATIC ${CUTPOUR_SOURCES})
add_library(cutpour::cutpour ALIAS cutpour_lib)
target_include_directories(cutpour_lib PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(cutpour_lib SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS} /usr/include/bullet)
target_compile_definitions(cutpour_lib PUBLIC BT_USE_DOUBLE_PRECISION
  CUTPOUR_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_options(cutpour_lib PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_lib PUBLIC cutpour_render cutpour_planning cutpour_fluid
  Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json yaml-cpp ${urdfdom_LIBRARIES}
  LinearMath-float64 BulletCollision-float64 BulletDynamics-float64)
set_target_properties(cutpour_lib PROPERTIES OUTPUT_NAME cutpour POSITION_INDEPENDENT_CODE ON)

# Benchmarks that compare against other libraries (KDL) live apart from the core.
file(GLOB CUTPOUR_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
list(FILTER CUTPOUR_BENCH_SOURCES EXCLUDE REGEX "/bench/pour_bench")
add_library(cutpour_bench STATIC ${CUTPOUR_BENCH_SOURCES})
target_include_directories(cutpour_bench PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_include_directories(cutpour_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_options(cutpour_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_bench PUBLIC cutpour_lib PRIVATE ${orocos_kdl_LIBRARIES})

file(GLOB CUTPOUR_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/cutpour/*.cpp)
add_executable(cutpour ${CUTPOUR_APP_SOURCES})
target_compile_options(cutpour PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour PRIVATE cutpour_lib cutpour_bench CLI11::CLI11)

# The planning benchmark: JSON timings of the problems in tests/planning/problems.hpp.
add_executable(cutpour_planning_bench ${PROJECT_SOURCE_DIR}/bench/planning/planning_bench.cpp)
target_include_directories(cutpour_planning_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/planning)
target_compile_options(cutpour_planning_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_planning_bench PRIVATE cutpour_planning)


# The scripted pour benchmark of the fluid (bench/pour_bench.hpp) and its printer.
add_library(cutpour_pour_bench_lib STATIC ${PROJECT_SOURCE_DIR}/bench/pour_bench.cpp)
target_include_directories(cutpour_pour_bench_lib PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_compile_options(cutpour_pour_bench_lib PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_pour_bench_lib PUBLIC cutpour_fluid nlohmann_json::nlohmann_json)
add_executable(cutpour_pour_bench ${PROJECT_SOURCE_DIR}/bench/pour_bench_main.cpp)
target_compile_options(cutpour_pour_bench PRIVATE ${CUTPOUR_WARNINGS})
target_link_libraries(cutpour_pour_bench PRIVATE cutpour_pour_bench_lib)

install(TARGETS cutpour cutpour_lib cutpour_planning cutpour_render cutpour_fluid
  EXPORT cutpourTargets)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY data/ DESTINATION share/cutpour/data)
install(EXPORT cutpourTargets NAMESPACE cutpour:: DESTINATION lib/cmake/cutpour)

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
endif()

# libFuzzer targets (fuzz/*_fuzz.cpp); configure with CXX=clang++-14.
option(CUTPOUR_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(CUTPOUR_BUILD_FUZZERS)
  target_compile_options(cutpour_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  file(GLOB CUTPOUR_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
  foreach(source ${CUTPOUR_FUZZ_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE ${CUTPOUR_WARNINGS} -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE cutpour_lib)
  endforeach()
endif()
