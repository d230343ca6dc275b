# A program outside cutpour's tree, built against the installed package (tests/package/run.cmake).
cmake_minimum_required(VERSION 3.25)
project(cutpour_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(cutpour 0.1 CONFIG REQUIRED)
add_executable(cutpour_downstream main.cpp)
target_link_libraries(cutpour_downstream PRIVATE cutpour::cutpour)
install(TARGETS cutpour_downstream)
