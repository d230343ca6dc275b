# Checks the includes of src/, include/, apps/, bench/, fuzz/ and tests/ against the layers of
# cmake/CutpourLayers.cmake:
#
#   cmake -DROOT=<source tree> -P cmake/check_layers.cmake
#
# Fails (and names every offending file and include) when
#  - a module includes `cutpour/<other>/...` of a module it does not use (directly, or through
#    the public dependencies of the modules it uses), or a public header includes a private
#    module's header;
#  - a public header (include/) includes a third-party header other than the public
#    dependencies' (CUTPOUR_PUBLIC_THIRD_PARTY_PREFIXES);
#  - a folder of src/ or include/cutpour/ is not a module of the table;
#  - a program, benchmark, fuzzer or test includes `cutpour/<module>/...` that its entry of
#    CUTPOUR_CLIENTS does not allow (tests/<module>/: what the module may use, and the module),
#    a test helper of tests/<module>/ that it may not use, or a module's sources (src/...), or
#    is covered by no entry.
# The `layering` test runs it on the tree; `layering.rejects_forbidden_includes` runs it on
# tests/layering/forbidden/, a small tree that breaks each rule once (-DEXPECT_ERRORS=N: succeed
# when exactly N errors are found).
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_layers.cmake")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/CutpourLayers.cmake)

set(PUBLIC_MODULES ${CUTPOUR_MODULES})
list(REMOVE_ITEM PUBLIC_MODULES ${CUTPOUR_PRIVATE_MODULES})
foreach(module IN LISTS CUTPOUR_MODULES)
  cutpour_layer_closure(${module} unused)  # fails on a cycle or an unknown module
  cutpour_layer_visible(${module} VISIBLE_${module})
endforeach()

set(errors)
macro(layer_error text)
  list(APPEND errors "${text}")
endmacro()

# Folders that are not modules.
file(GLOB entries LIST_DIRECTORIES true RELATIVE ${ROOT}/src ${ROOT}/src/*)
file(GLOB public_entries LIST_DIRECTORIES true RELATIVE ${ROOT}/include/cutpour
  ${ROOT}/include/cutpour/*)
foreach(entry IN LISTS entries public_entries)
  if((IS_DIRECTORY ${ROOT}/src/${entry} OR IS_DIRECTORY ${ROOT}/include/cutpour/${entry})
     AND NOT entry IN_LIST CUTPOUR_MODULES)
    layer_error("${entry}/: not a module of cmake/CutpourLayers.cmake (add it to the table)")
  endif()
endforeach()

file(GLOB_RECURSE files RELATIVE ${ROOT}
  ${ROOT}/src/*.cpp ${ROOT}/src/*.hpp ${ROOT}/src/*.h
  ${ROOT}/include/*.hpp ${ROOT}/include/*.h)
list(SORT files)
foreach(file IN LISTS files)
  # The module the file belongs to, and whether it is a public (installed) header.
  set(public FALSE)
  if(file MATCHES "^include/cutpour/([^/]+)/")
    set(module ${CMAKE_MATCH_1})
    set(public TRUE)
  elseif(file MATCHES "^include/cutpour/[^/]+$")
    set(module core)
    set(public TRUE)
  elseif(file MATCHES "^include/")
    layer_error("${file}: public headers belong in include/cutpour/<module>/")
    continue()
  elseif(file MATCHES "^src/([^/]+)/")
    set(module ${CMAKE_MATCH_1})
  else()
    set(module core)
  endif()
  if(NOT module IN_LIST CUTPOUR_MODULES)
    continue()  # reported above
  endif()
  if(public AND module IN_LIST CUTPOUR_PRIVATE_MODULES)
    layer_error("${file}: ${module} is private: its headers belong in src/${module}/include/")
  endif()

  file(STRINGS ${ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(line IN LISTS includes)
    string(STRIP "${line}" line)
    if(line MATCHES "\"cutpour/([^\"]+)\"")
      set(path ${CMAKE_MATCH_1})
      if(path MATCHES "^([^/]+)/")
        set(used ${CMAKE_MATCH_1})
      else()
        set(used core)
      endif()
      if(used STREQUAL module)
        continue()
      endif()
      if(NOT used IN_LIST CUTPOUR_MODULES)
        layer_error("${file}: ${line}: '${used}' is not a module")
      elseif(NOT used IN_LIST VISIBLE_${module})
        string(REPLACE ";" " " uses "${VISIBLE_${module}}")
        layer_error("${file}: ${line}: ${module} may not use ${used} (it uses: ${uses})")
      elseif(public AND used IN_LIST CUTPOUR_PRIVATE_MODULES)
        layer_error("${file}: ${line}: a public header may not use the private module ${used}")
      endif()
    elseif(public AND line MATCHES "<([^>]+)>")
      set(header ${CMAKE_MATCH_1})
      if(NOT header MATCHES "[/.]")
        continue()  # the standard library
      endif()
      set(allowed FALSE)
      foreach(prefix IN LISTS CUTPOUR_PUBLIC_THIRD_PARTY_PREFIXES)
        string(FIND "${header}" "${prefix}" at)
        if(at EQUAL 0)
          set(allowed TRUE)
        endif()
      endforeach()
      if(NOT allowed)
        string(REPLACE ";" " " prefixes "${CUTPOUR_PUBLIC_THIRD_PARTY_PREFIXES}")
        layer_error("${file}: ${line}: a public header may include third-party headers of the public dependencies only (${prefixes})")
      endif()
    endif()
  endforeach()
endforeach()

# Programs, benchmarks, fuzzers and tests (CUTPOUR_CLIENTS).
file(GLOB_RECURSE client_files RELATIVE ${ROOT}
  ${ROOT}/apps/*.cpp ${ROOT}/apps/*.hpp ${ROOT}/apps/*.h
  ${ROOT}/bench/*.cpp ${ROOT}/bench/*.hpp ${ROOT}/bench/*.h
  ${ROOT}/fuzz/*.cpp ${ROOT}/fuzz/*.hpp ${ROOT}/fuzz/*.h
  ${ROOT}/tests/*.cpp ${ROOT}/tests/*.hpp ${ROOT}/tests/*.h)
list(FILTER client_files EXCLUDE REGEX "^tests/layering/")
list(SORT client_files)
foreach(file IN LISTS client_files)
  # What the file may use: the longest matching entry, or a module's tests.
  set(who)
  set(allowed)
  if(file MATCHES "^tests/([^/]+)/" AND CMAKE_MATCH_1 IN_LIST CUTPOUR_MODULES)
    set(who "tests of ${CMAKE_MATCH_1}")
    set(allowed ${CMAKE_MATCH_1} ${VISIBLE_${CMAKE_MATCH_1}})
  else()
    set(best -1)
    foreach(entry IN LISTS CUTPOUR_CLIENTS)
      if(NOT entry MATCHES "^([^=]+)=(.*)$")
        message(FATAL_ERROR "layers: CUTPOUR_CLIENTS entry '${entry}' is not <prefix>=<uses>")
      endif()
      set(prefix ${CMAKE_MATCH_1})
      set(uses ${CMAKE_MATCH_2})
      string(LENGTH "${prefix}" length)
      string(FIND "${file}" "${prefix}" at)
      if(at EQUAL 0 AND length GREATER best)
        set(best ${length})
        set(who "${prefix} (${uses})")
        set(best_uses ${uses})
      endif()
    endforeach()
    if(best LESS 0)
      layer_error("${file}: no entry of CUTPOUR_CLIENTS covers it")
      continue()
    endif()
    separate_arguments(best_uses UNIX_COMMAND "${best_uses}")
    foreach(use IN LISTS best_uses)
      if(use STREQUAL "public")
        list(APPEND allowed ${PUBLIC_MODULES})
      elseif(use IN_LIST CUTPOUR_MODULES)
        list(APPEND allowed ${use} ${VISIBLE_${use}})
      else()
        message(FATAL_ERROR "layers: CUTPOUR_CLIENTS: '${use}' is not a module (${who})")
      endif()
    endforeach()
  endif()
  list(REMOVE_DUPLICATES allowed)

  file(STRINGS ${ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(line IN LISTS includes)
    string(STRIP "${line}" line)
    if(NOT line MATCHES "[<\"]([^>\"]+)[>\"]")
      continue()
    endif()
    set(path ${CMAKE_MATCH_1})
    if(path MATCHES "(^|/)src/")
      layer_error("${file}: ${line}: ${who} may not include a module's sources")
    elseif(path MATCHES "^cutpour/")
      if(path MATCHES "^cutpour/([^/]+)/")
        set(used ${CMAKE_MATCH_1})
      else()
        set(used core)
      endif()
      if(NOT used IN_LIST CUTPOUR_MODULES)
        layer_error("${file}: ${line}: '${used}' is not a module")
      elseif(NOT used IN_LIST allowed)
        string(REPLACE ";" " " uses "${allowed}")
        layer_error("${file}: ${line}: ${who} may not use ${used} (it may use: ${uses})")
      endif()
    elseif(file MATCHES "^tests/" AND path MATCHES "^([^/]+)/[^/]+$"
           AND CMAKE_MATCH_1 IN_LIST CUTPOUR_MODULES AND EXISTS ${ROOT}/tests/${path})
      # A helper of another module's tests, e.g. "world/world_fixture.hpp".
      if(NOT CMAKE_MATCH_1 IN_LIST allowed)
        string(REPLACE ";" " " uses "${allowed}")
        layer_error("${file}: ${line}: ${who} may not use ${CMAKE_MATCH_1}'s test helpers (it may use: ${uses})")
      endif()
    endif()
  endforeach()
endforeach()
list(APPEND files ${client_files})

list(LENGTH files checked)
list(LENGTH errors count)
if(DEFINED EXPECT_ERRORS)  # the checker's own test: exactly this many, each printed
  foreach(e IN LISTS errors)
    message("layering: ${e}")
  endforeach()
  if(NOT count EQUAL EXPECT_ERRORS)
    message(FATAL_ERROR "layering: ${count} errors in ${ROOT}, expected ${EXPECT_ERRORS}")
  endif()
  message("layering: the ${count} expected errors found")
  return()
endif()
if(errors)
  foreach(e IN LISTS errors)
    message("layering: ${e}")
  endforeach()
  message(FATAL_ERROR "layering: ${count} forbidden include(s) in ${checked} files")
endif()
message("layering: ${checked} files of ${ROOT} follow cmake/CutpourLayers.cmake")
