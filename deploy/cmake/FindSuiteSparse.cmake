# FindSuiteSparse: Debian's SuiteSparse 5.12 ships no CMake config. This module
# defines the imported targets SuiteSparse::SuiteSparseConfig and
# SuiteSparse::CHOLMOD, named like SuiteSparse >= 7's own config so that an
# upgrade needs no change in the targets that link them.
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_CONFIG_LIBRARY suitesparseconfig)
find_library(SuiteSparse_CHOLMOD_LIBRARY cholmod)
find_library(SuiteSparse_AMD_LIBRARY amd)
find_library(SuiteSparse_COLAMD_LIBRARY colamd)
find_library(SuiteSparse_CAMD_LIBRARY camd)
find_library(SuiteSparse_CCOLAMD_LIBRARY ccolamd)

if(SuiteSparse_INCLUDE_DIR AND EXISTS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h")
  file(STRINGS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h" _ss_ver
       REGEX "#define SUITESPARSE_MAIN_VERSION|#define SUITESPARSE_SUB_VERSION")
  string(REGEX MATCHALL "[0-9]+" _ss_nums "${_ss_ver}")
  list(JOIN _ss_nums "." SuiteSparse_VERSION)
endif()

set(SuiteSparse_CHOLMOD_FOUND FALSE)
if(SuiteSparse_CHOLMOD_LIBRARY AND SuiteSparse_AMD_LIBRARY AND SuiteSparse_COLAMD_LIBRARY)
  set(SuiteSparse_CHOLMOD_FOUND TRUE)
endif()

find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR SuiteSparse_CONFIG_LIBRARY
  VERSION_VAR SuiteSparse_VERSION
  HANDLE_COMPONENTS)

if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::SuiteSparseConfig)
  add_library(SuiteSparse::SuiteSparseConfig UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::SuiteSparseConfig PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_CONFIG_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
endif()
if(SuiteSparse_CHOLMOD_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
  add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
  set(_cholmod_deps SuiteSparse::SuiteSparseConfig
      "${SuiteSparse_AMD_LIBRARY}" "${SuiteSparse_COLAMD_LIBRARY}")
  if(SuiteSparse_CAMD_LIBRARY AND SuiteSparse_CCOLAMD_LIBRARY)
    list(APPEND _cholmod_deps "${SuiteSparse_CAMD_LIBRARY}" "${SuiteSparse_CCOLAMD_LIBRARY}")
  endif()
  set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_cholmod_deps}")
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_CONFIG_LIBRARY SuiteSparse_CHOLMOD_LIBRARY
  SuiteSparse_AMD_LIBRARY SuiteSparse_COLAMD_LIBRARY SuiteSparse_CAMD_LIBRARY SuiteSparse_CCOLAMD_LIBRARY)
