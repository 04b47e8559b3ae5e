# Writes granwave/build_info.hpp into the build tree: the version, the build type and the
# versions of the libraries found. Sources include the header; nothing else defines these.
# The git revision changes without a new configure: cmake/git_revision.cmake writes it at
# every build.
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
