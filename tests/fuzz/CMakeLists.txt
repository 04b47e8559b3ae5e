# libFuzzer targets (GRANWAVE_FUZZ=ON, clang; docs/testing.md). scripts/fuzz.sh runs them
# for a given time; ctest here replays regressions/TARGET/ (inputs of fixed findings and a
# few seeds) and, for fuzz_input, the shipped inputs/*.toml.
# files/: the templates the HDF5 target damages (made by `granwave run` and `granwave relax`
# from files/template.toml; scripts/fuzz.sh --remake-templates makes them again).
function(granwave_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;REPLAY" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  file(GLOB _inputs CONFIGURE_DEPENDS ${_regressions}/* ${F_REPLAY})
  if(_inputs)
    # Given files instead of a corpus directory, libFuzzer runs each once and stops.
    add_test(NAME ${name}_regressions COMMAND ${name} ${_inputs})
    set_tests_properties(${name}_regressions PROPERTIES LABELS fuzz TIMEOUT 300
      ENVIRONMENT "GRANWAVE_FUZZ_FILES=${CMAKE_CURRENT_SOURCE_DIR}/files")
  endif()
endfunction()

granwave_fuzz_target(fuzz_input SOURCES fuzz_input.cpp LIBS granwave_config
                     REPLAY ${PROJECT_SOURCE_DIR}/inputs/*.toml)
granwave_fuzz_target(fuzz_hdf5_files SOURCES fuzz_hdf5_files.cpp hdf5_mutator.cpp
                     LIBS granwave_simulation granwave_reports HDF5::HDF5)
