# One static library per layer; dependencies point down only:
# core -> contact -> domain -> neighbor -> integrate -> {sources, probes, packing, io,
# analysis, config, lattice} -> {simulation, reports, eigen} -> workflows -> app -> drivers;
# parallel (the MPI communicator) and parallel_io (parallel HDF5 file access) are the MPI
# users besides eigen and the drivers.
#
# Each layer is granwave_<name> here and granwave::<name> for users (build tree, add_subdirectory
# and installed package alike); granwave::granwave (below) links them all. The property
# GRANWAVE_LAYERS keeps the declaration order, which is a dependency order (cmake/install.cmake
# writes the pkg-config link line from it).
function(granwave_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(_srcs)
    add_library(granwave_${name} STATIC ${_srcs})
    target_include_directories(granwave_${name} PUBLIC ${GRANWAVE_INCLUDE})
    target_link_libraries(granwave_${name} PUBLIC ${L_DEPS})
  else()
    add_library(granwave_${name} INTERFACE)
    target_include_directories(granwave_${name} INTERFACE ${GRANWAVE_INCLUDE})
    target_link_libraries(granwave_${name} INTERFACE ${L_DEPS})
  endif()
  set_target_properties(granwave_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(granwave::${name} ALIAS granwave_${name})
  set_property(GLOBAL APPEND PROPERTY GRANWAVE_LAYERS granwave_${name})
endfunction()

granwave_layer(core)
granwave_layer(contact DEPS granwave_core)
granwave_layer(domain DEPS granwave_core)
granwave_layer(parallel DEPS granwave_domain MPI::MPI_CXX)
granwave_layer(neighbor DEPS granwave_domain)
granwave_layer(integrate DEPS granwave_neighbor granwave_contact hwy::hwy)
# SSSE3 adds nothing to SSE4 for doubles; AVX3_DL nothing to AVX3: fewer copies to compile.
# HWY_TARGET_INCLUDE names force_pass_kernels.cpp from src/.
target_include_directories(granwave_integrate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(granwave_integrate PRIVATE "HWY_DISABLED_TARGETS=(HWY_SSSE3|HWY_AVX3_DL|HWY_EMU128)")
granwave_layer(sources DEPS granwave_core)
granwave_layer(probes DEPS granwave_integrate)
granwave_layer(packing DEPS granwave_domain)
granwave_layer(config DEPS granwave_contact PkgConfig::TOMLPP)
granwave_layer(io DEPS granwave_core HDF5::HDF5 hdf5::hdf5_hl MPI::MPI_C)
# Parallel I/O: the run file opened from every rank (MPI-IO driver of parallel HDF5).
granwave_layer(parallel_io DEPS granwave_parallel granwave_io)
granwave_layer(analysis DEPS granwave_core PkgConfig::FFTW LAPACK::LAPACK)
granwave_layer(lattice DEPS granwave_core LAPACK::LAPACK)
# The only PETSc/SLEPc user.
granwave_layer(eigen DEPS granwave_packing granwave_neighbor granwave_contact granwave_config granwave_io
               PkgConfig::SLEPC PkgConfig::PETSC MPI::MPI_CXX LAPACK::LAPACK)
# One simulation: setup, relaxation, the step loop, checkpoints, records and the run file.
granwave_layer(simulation DEPS granwave_parallel_io granwave_integrate granwave_sources granwave_probes
               granwave_packing granwave_config granwave_io)
# The reports on run files and lattice models (analysis report, lattice file).
granwave_layer(reports DEPS granwave_config granwave_contact granwave_io granwave_analysis granwave_lattice
               nlohmann_json::nlohmann_json)
# Many simulations: ensembles of realizations, standing-wave modes.
granwave_layer(workflows DEPS granwave_simulation granwave_reports granwave_analysis)
# The command line: one file per subcommand.
granwave_layer(app DEPS granwave_workflows granwave_simulation granwave_reports granwave_eigen
               CLI11::CLI11 nlohmann_json::nlohmann_json)
# The revision `--version` names, rewritten at every build only if it changed (only
# cli.cpp includes it, and it is not installed).
set(_revision_dir ${PROJECT_BINARY_DIR}/generated_revision)
add_custom_target(granwave_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${_revision_dir}/granwave/git_revision.hpp -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${_revision_dir}/granwave/git_revision.hpp
  COMMENT "git revision for --version" VERBATIM)
add_dependencies(granwave_app granwave_git_revision)
target_include_directories(granwave_app PRIVATE ${_revision_dir})

# Everything a program using the C++ API needs, as one target: granwave::granwave. (The
# name granwave itself is the executable's.)
get_property(_layers GLOBAL PROPERTY GRANWAVE_LAYERS)
add_library(granwave_library INTERFACE)
target_link_libraries(granwave_library INTERFACE ${_layers})
target_compile_features(granwave_library INTERFACE cxx_std_20)
if(GRANWAVE_SANITIZE)
  # Programs linking a sanitized build's archives need the sanitizer runtimes.
  target_link_options(granwave_library INTERFACE -fsanitize=${GRANWAVE_SANITIZE})
endif()
set_target_properties(granwave_library PROPERTIES EXPORT_NAME granwave)
add_library(granwave::granwave ALIAS granwave_library)
