# Writes granwave/build_info.hpp into the build tree: the version, the git revision at
# configure time ("unknown" outside a git checkout), the build type and the versions of
# the libraries found. Sources include the header; nothing else defines these.
find_package(Git QUIET)
set(GRANWAVE_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _revision OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _git_status ERROR_QUIET)
  if(_git_status EQUAL 0 AND _revision)
    set(GRANWAVE_GIT_REVISION ${_revision})
  endif()
endif()

# Open MPI by its release (its pkg-config file); any other MPI by the standard level.
pkg_check_modules(OMPI QUIET ompi)
if(OMPI_FOUND)
  set(GRANWAVE_MPI_VERSION "Open MPI ${OMPI_VERSION}")
else()
  set(GRANWAVE_MPI_VERSION "MPI ${MPI_C_VERSION}")
endif()
foreach(_dep HDF5 PETSC SLEPC FFTW)
  if(NOT ${_dep}_VERSION)
    set(${_dep}_VERSION "unknown")
  endif()
endforeach()

set(GRANWAVE_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/generated)
configure_file(${PROJECT_SOURCE_DIR}/cmake/build_info.hpp.in
               ${GRANWAVE_GENERATED_INCLUDE}/granwave/build_info.hpp @ONLY)
