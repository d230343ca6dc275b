# Checks the includes of src/ and include/ against the layers of cmake/CutpourLayers.cmake:
#
#   cmake -DROOT=<source tree> -P cmake/check_layers.cmake
#
# Fails (and names every offending file and include) when
#  - a module includes `cutpour/<other>/...` of a module it does not use (directly, or through
#    the public dependencies of the modules it uses), or a public header includes a private
#    module's header;
#  - a public header (include/) includes a third-party header other than the public
#    dependencies' (CUTPOUR_PUBLIC_THIRD_PARTY_PREFIXES);
#  - a folder of src/ or include/cutpour/ is not a module of the table.
# The `layering` test runs it on the tree; `layering.rejects_forbidden_includes` runs it on
# tests/layering/forbidden/, a small tree that breaks each rule once (-DEXPECT_ERRORS=N: succeed
# when exactly N errors are found).
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_layers.cmake")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/CutpourLayers.cmake)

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
