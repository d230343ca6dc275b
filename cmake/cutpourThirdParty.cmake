# Imported targets for the third-party libraries whose packages define none, so that neither
# the build nor the installed package (cutpourTargets.cmake) names a library by the path it
# had on the build machine. Included by CMakeLists.txt and, installed next to it, by
# cutpourConfig.cmake, each after finding the packages:
#
#   find_package(ompl)                                         # OMPL_LIBRARY_DIRS, ...
#   find_package(Bullet CONFIG CONFIGS BulletConfig-float64.cmake)  # BULLET_ROOT_DIR, ...
#   find_package(PkgConfig)                                    # for osmesa
#
# It defines (each once per directory, where it is missing):
#   cutpour_third_party::OMPL    libompl (Debian's OMPL config defines variables, no targets;
#                                its OMPL_LIBRARIES names boost's development symlinks, which
#                                libompl-dev does not install, and libompl.so names its own
#                                dependencies, so it is linked alone)
#   cutpour_third_party::Bullet  Bullet's dynamics, collision and linear math in double
#                                precision (BT_USE_DOUBLE_PRECISION, its include directory)
#   PkgConfig::CUTPOUR_OSMESA    OSMesa, from pkg-config
# and sets CUTPOUR_THIRD_PARTY_ERROR to what is missing ("" when all were found). The
# libraries are found where the packages are now, not where they were when cutpour was built.
set(CUTPOUR_THIRD_PARTY_ERROR "")

if(NOT TARGET cutpour_third_party::OMPL)
  find_library(CUTPOUR_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH)
  if(CUTPOUR_OMPL_LIBRARY AND OMPL_INCLUDE_DIR)
    add_library(cutpour_third_party::OMPL UNKNOWN IMPORTED)
    set_target_properties(cutpour_third_party::OMPL PROPERTIES
      IMPORTED_LOCATION "${CUTPOUR_OMPL_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}")
  else()
    string(APPEND CUTPOUR_THIRD_PARTY_ERROR
      " libompl (in '${OMPL_LIBRARY_DIRS}') or its headers ('${OMPL_INCLUDE_DIR}');")
  endif()
endif()

if(NOT TARGET cutpour_third_party::Bullet)
  set(cutpour_bullet_targets)
  foreach(lib BulletDynamics LinearMath BulletCollision)
    find_library(CUTPOUR_BULLET_${lib}_LIBRARY NAMES ${lib}-float64
      HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS})
    if(CUTPOUR_BULLET_${lib}_LIBRARY)
      add_library(cutpour_third_party::${lib} UNKNOWN IMPORTED)
      set_target_properties(cutpour_third_party::${lib} PROPERTIES
        IMPORTED_LOCATION "${CUTPOUR_BULLET_${lib}_LIBRARY}")
      list(APPEND cutpour_bullet_targets cutpour_third_party::${lib})
    else()
      string(APPEND CUTPOUR_THIRD_PARTY_ERROR " Bullet's lib${lib}-float64;")
    endif()
  endforeach()
  find_path(CUTPOUR_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h
    HINTS ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR} PATH_SUFFIXES bullet)
  if(NOT CUTPOUR_BULLET_INCLUDE_DIR)
    string(APPEND CUTPOUR_THIRD_PARTY_ERROR " Bullet's headers;")
  endif()
  list(LENGTH cutpour_bullet_targets found)
  if(found EQUAL 3 AND CUTPOUR_BULLET_INCLUDE_DIR)
    add_library(cutpour_third_party::Bullet INTERFACE IMPORTED)
    set_target_properties(cutpour_third_party::Bullet PROPERTIES
      INTERFACE_LINK_LIBRARIES "${cutpour_bullet_targets}"
      INTERFACE_INCLUDE_DIRECTORIES "${CUTPOUR_BULLET_INCLUDE_DIR}"
      INTERFACE_COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION)
  endif()
  unset(cutpour_bullet_targets)
  unset(found)
endif()

if(NOT TARGET PkgConfig::CUTPOUR_OSMESA)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(CUTPOUR_OSMESA QUIET IMPORTED_TARGET osmesa)
  endif()
  if(NOT TARGET PkgConfig::CUTPOUR_OSMESA)
    string(APPEND CUTPOUR_THIRD_PARTY_ERROR " osmesa (pkg-config);")
  endif()
endif()
