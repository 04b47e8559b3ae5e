# granwave.pc for `pkg-config --cflags --libs granwave`. The archives are listed users
# first (the reverse of GRANWAVE_LAYERS' declaration order), so a one-pass static link
# resolves every symbol. Dependencies are pkg-config modules where the system has them
# (Debian: all of them), else the libraries and include directories CMake found.
# The file finds its prefix from its own place (${pcfiledir}), so it stays right for any
# `cmake --install --prefix`.
set(_pc_requires tomlplusplus PETSc SLEPc fftw3 nlohmann_json)
set(_pc_libs "")
set(_pc_cflags "")

# A module stands in for what CMake found only if it names the same include directory.
function(_granwave_pc_module var module include_dir)
  pkg_check_modules(_GWPC_${module} QUIET ${module})
  set(${var} "" PARENT_SCOPE)
  if(_GWPC_${module}_FOUND AND (NOT include_dir OR include_dir IN_LIST _GWPC_${module}_INCLUDE_DIRS
                                OR NOT _GWPC_${module}_INCLUDE_DIRS))
    set(${var} ${module} PARENT_SCOPE)
  endif()
endfunction()

list(GET HDF5_C_INCLUDE_DIRS 0 _hdf5_include)
_granwave_pc_module(_hdf5_module hdf5-openmpi "${_hdf5_include}")
# The high-level library (dimension scales on /signals) has no module of its own.
list(APPEND _pc_libs ${HDF5_HL_LIBRARIES})
if(_hdf5_module)
  list(APPEND _pc_requires ${_hdf5_module})
else()
  list(APPEND _pc_libs ${HDF5_C_LIBRARIES})
  list(APPEND _pc_cflags ${HDF5_C_INCLUDE_DIRS})
endif()
_granwave_pc_module(_mpi_module ompi-cxx "")
if(_mpi_module)
  list(APPEND _pc_requires ${_mpi_module})
else()
  list(APPEND _pc_libs ${MPI_CXX_LIBRARIES} ${MPI_C_LIBRARIES})
  list(APPEND _pc_cflags ${MPI_CXX_INCLUDE_DIRS})
endif()
_granwave_pc_module(_lapack_module lapack "")
if(_lapack_module)
  list(APPEND _pc_requires ${_lapack_module})
else()
  list(APPEND _pc_libs ${LAPACK_LIBRARIES})
endif()
_granwave_pc_module(_cli11_module CLI11 "")
if(_cli11_module)
  list(APPEND _pc_requires ${_cli11_module})
elseif(CLI11_INCLUDE_DIR)
  list(APPEND _pc_cflags ${CLI11_INCLUDE_DIR})
endif()

get_property(_granwave_layers GLOBAL PROPERTY GRANWAVE_LAYERS)
set(_pc_archives "")
foreach(_layer IN LISTS _granwave_layers)
  get_target_property(_type ${_layer} TYPE)
  if(_type STREQUAL "STATIC_LIBRARY")
    list(PREPEND _pc_archives ${_layer})
  endif()
endforeach()
list(TRANSFORM _pc_archives PREPEND "-l")
# A sanitized build's archives need the sanitizer runtimes in every program linking them.
if(GRANWAVE_SANITIZE)
  list(APPEND _pc_libs -fsanitize=${GRANWAVE_SANITIZE})
endif()
list(REMOVE_DUPLICATES _pc_cflags)
list(TRANSFORM _pc_cflags PREPEND "-I")
list(JOIN _pc_requires ", " GRANWAVE_PC_REQUIRES)
string(JOIN " " GRANWAVE_PC_LIBS ${_pc_archives} ${_pc_libs})
string(JOIN " " GRANWAVE_PC_CFLAGS -I\${includedir} ${_pc_cflags})

set(GRANWAVE_PC_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH GRANWAVE_PC_TO_PREFIX /${GRANWAVE_PC_INSTALL_DIR} /)
string(REGEX REPLACE "/$" "" GRANWAVE_PC_TO_PREFIX "${GRANWAVE_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/granwave.pc.in ${PROJECT_BINARY_DIR}/granwave.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/granwave.pc DESTINATION ${GRANWAVE_PC_INSTALL_DIR})
