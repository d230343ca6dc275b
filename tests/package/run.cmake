# The `package` test: installs the build tree into a temporary prefix, builds
# tests/package/downstream/ against it with find_package(cutpour CONFIG), installs that program
# next to cutpour and runs it, without $CUTPOUR_DATA_DIR: it must find the installed data.
#
#   cmake -DBUILD=<cutpour build tree> -DSOURCE=<cutpour source tree> -DWORK=<scratch dir> -P run.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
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
run(${CMAKE_COMMAND} -S ${SOURCE}/tests/package/downstream -B ${WORK}/build -G Ninja
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${CMAKE_COMMAND} --install ${WORK}/build --prefix ${prefix})
run(${prefix}/bin/cutpour_downstream)
message("${out}")
if(NOT out MATCHES "data ${prefix}/share/cutpour/data\nalternatives [1-9]")
  message(FATAL_ERROR "package: the downstream program did not use the installed data")
endif()
