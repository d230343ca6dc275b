# The `package` test: installs the build tree into a temporary prefix, checks that the exported
# targets name no path of this machine (third-party libraries are imported targets, found again
# by cutpourConfig.cmake), copies the prefix to another directory and removes the original,
# builds tests/package/downstream/ against the copy with find_package(cutpour CONFIG), installs
# that program into the copy and runs it, without $CUTPOUR_DATA_DIR: it must find the copy's
# data.
#
#   cmake -DBUILD=<cutpour build tree> -DSOURCE=<cutpour source tree> -DWORK=<scratch dir> -P run.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
set(moved ${WORK}/elsewhere/cutpour)
unset(ENV{CUTPOUR_DATA_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "package: `${command}` failed (${rc}):\n${out}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})

# The exported targets link targets and name directories relative to the prefix only.
file(GLOB exports ${prefix}/lib/cmake/cutpour/cutpourTargets*.cmake)
if(NOT exports)
  message(FATAL_ERROR "package: no cutpourTargets*.cmake in ${prefix}/lib/cmake/cutpour")
endif()
set(absolute)
foreach(file IN LISTS exports)
  file(STRINGS ${file} lines REGEX "INTERFACE_(LINK_LIBRARIES|INCLUDE_DIRECTORIES)")
  foreach(line IN LISTS lines)
    # A list entry that is an absolute path, alone or in a generator expression ($<...:/...>).
    if(line MATCHES "[\";:]/")
      list(APPEND absolute "${file}: ${line}")
    endif()
  endforeach()
endforeach()
if(absolute)
  list(JOIN absolute "\n  " text)
  message(FATAL_ERROR "package: the exported targets name absolute paths:\n  ${text}")
endif()

# The package from another prefix: a copy, the original gone.
file(MAKE_DIRECTORY ${WORK}/elsewhere)
run(${CMAKE_COMMAND} -E copy_directory ${prefix} ${moved})
file(REMOVE_RECURSE ${prefix})

run(${CMAKE_COMMAND} -S ${SOURCE}/tests/package/downstream -B ${WORK}/build -G Ninja
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${moved})
file(STRINGS ${WORK}/build/CMakeCache.txt found REGEX "^cutpour_DIR:")
if(NOT found STREQUAL "cutpour_DIR:PATH=${moved}/lib/cmake/cutpour")
  message(FATAL_ERROR "package: the downstream build found '${found}', not the copy in ${moved}")
endif()
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${CMAKE_COMMAND} --install ${WORK}/build --prefix ${moved})
run(${moved}/bin/cutpour_downstream)
message("${out}")
if(NOT out MATCHES "data ${moved}/share/cutpour/data\nalternatives [1-9]")
  message(FATAL_ERROR "package: the downstream program did not use the installed data")
endif()
