# Unit tests mirror src/: tests/<layer>/*.cpp become one executable test_<layer>.
# Tests that drive the granwave binary get its path as GRANWAVE_BINARY and the source
# tree as GRANWAVE_SOURCE_DIR.
function(granwave_test_dir dir)
  cmake_parse_arguments(T "NEEDS_BINARY" "" "LIBS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(test_${dir} ${_srcs})
  target_link_libraries(test_${dir} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(test_${dir} PRIVATE
    GRANWAVE_BINARY="$<TARGET_FILE:granwave>"
    GRANWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(test_${dir} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(T_NEEDS_BINARY)
    add_dependencies(test_${dir} granwave)
  endif()
  gtest_discover_tests(test_${dir} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
endfunction()

# A shell-script test that drives the binary on one shipped input:
# `tests/SCRIPT BINARY inputs/INPUT WORKDIR`, run as root under Open MPI.
function(granwave_script_test name script input)
  cmake_parse_arguments(T "" "TIMEOUT;PROCESSORS" "LABELS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:granwave>
                   ${PROJECT_SOURCE_DIR}/inputs/${input} ${CMAKE_CURRENT_BINARY_DIR}/${name}_work)
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} PROCESSORS ${T_PROCESSORS}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endfunction()

granwave_test_dir(core LIBS granwave_core)
granwave_test_dir(contact LIBS granwave_contact)
granwave_test_dir(domain LIBS granwave_domain)
granwave_test_dir(neighbor LIBS granwave_neighbor)
granwave_test_dir(integrate LIBS granwave_integrate granwave_packing granwave_sources)
granwave_test_dir(sources LIBS granwave_sources granwave_packing)
granwave_test_dir(probes LIBS granwave_probes granwave_packing)
granwave_test_dir(packing LIBS granwave_packing granwave_neighbor)
granwave_test_dir(config LIBS granwave_config)
granwave_test_dir(io LIBS granwave_io)
granwave_test_dir(analysis LIBS granwave_analysis)
granwave_test_dir(lattice LIBS granwave_lattice granwave_analysis)
granwave_test_dir(simulation LIBS granwave_simulation)
granwave_test_dir(reports LIBS granwave_reports)
granwave_test_dir(workflows LIBS granwave_workflows)
granwave_test_dir(app LIBS granwave_app)
granwave_test_dir(cli NEEDS_BINARY LIBS granwave_io nlohmann_json::nlohmann_json)
# blowup_test.cpp runs some of its cases on several ranks.
target_compile_definitions(test_cli PRIVATE GRANWAVE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
granwave_test_dir(physics LIBS granwave_workflows granwave_io granwave_analysis)
# Issue 18 acceptance 1: each shipped polydisperse input relaxes to rest (a run without a
# pulse moves < 1 % of the pulse at layer 100), one ctest per input of the list in the test.
add_executable(test_at_rest physics/at_rest/at_rest_test.cpp)
target_link_libraries(test_at_rest PRIVATE granwave_workflows granwave_io granwave_analysis
                      GTest::gtest_main)
target_compile_definitions(test_at_rest PRIVATE GRANWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_at_rest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/physics)
set(_at_rest_inputs da05 da1 da2 da2_hertz da2_kt02)
foreach(_index RANGE 4)
  list(GET _at_rest_inputs ${_index} _name)
  add_test(NAME at_rest_poly_p_wave_${_name}
           COMMAND test_at_rest --gtest_filter=PolydisperseInputs/AtRest.Input/${_index})
  set_tests_properties(at_rest_poly_p_wave_${_name} PROPERTIES LABELS physics TIMEOUT 900)
endforeach()

add_subdirectory(crosscheck)
# The Python package and granwave-plot.
add_subdirectory(python)

# MPI tests: one executable, run by ctest at 1, 2, 3 and 4 ranks.
# Every MPI test has a TIMEOUT of max(60 s, 3x its time on this 2-core machine), so that a
# hang (ranks taking different branches towards a collective) fails within minutes.
file(GLOB _mpi_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/*.cpp)
add_executable(test_parallel ${_mpi_tests})
target_link_libraries(test_parallel PRIVATE granwave_simulation granwave_parallel GTest::gtest)
target_compile_definitions(test_parallel PRIVATE GRANWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(ranks 1 2 3 4)
  add_test(NAME mpi_determinism_${ranks}_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe
                   ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_parallel> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(mpi_determinism_${ranks}_ranks PROPERTIES
    LABELS mpi TIMEOUT 60 PROCESSORS ${ranks}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()

# Every SIMD target of the force pass gives the scalar target's run file (one process).
add_test(NAME simd_targets_same_run_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integrate/simd_targets_run.sh $<TARGET_FILE:granwave>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/simd_targets)
set_tests_properties(simd_targets_same_run_files PROPERTIES TIMEOUT 180)

# A checkpoint replaced at every sample reuses the space of the ones before it (3-5 s).
add_test(NAME checkpoint_space_reuse
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/checkpoint_space_reuse.py
                 $<TARGET_FILE:granwave> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/space_reuse)
set_tests_properties(checkpoint_space_reuse PROPERTIES TIMEOUT 120)

# The same at the level of the run file a user gets, for a frictional S wave.
foreach(ranks 2 3 4)
  add_test(NAME run_file_bitwise_${ranks}_ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/run_file_ranks.sh $<TARGET_FILE:granwave>
                   ${PROJECT_SOURCE_DIR}/inputs/fcc_s_wave_kt02.toml ${ranks}
                   ${CMAKE_CURRENT_BINARY_DIR}/run_file_ranks)
  set_tests_properties(run_file_bitwise_${ranks}_ranks PROPERTIES
    LABELS mpi TIMEOUT 60 PROCESSORS ${ranks} RESOURCE_LOCK run_file_ranks
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()

# Written on some ranks (collective parallel HDF5 /signals), continued with --resume on
# others: the same bits as one uninterrupted process, snapshots and checkpoints included.
foreach(pair "2;3" "4;1" "1;4" "3;2" "1;3" "3;1")
  list(GET pair 0 first)
  list(GET pair 1 second)
  add_test(NAME resume_bitwise_${first}_then_${second}_ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/resume_ranks.sh $<TARGET_FILE:granwave>
                   ${PROJECT_SOURCE_DIR}/inputs/fcc_s_wave_kt02.toml ${first} ${second}
                   ${CMAKE_CURRENT_BINARY_DIR}/resume_ranks_${first}_${second})
  set_tests_properties(resume_bitwise_${first}_then_${second}_ranks PROPERTIES
    LABELS mpi TIMEOUT 60 PROCESSORS 4
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()

# Killed on 2 ranks past 40 %, resumed on 3: a readable incomplete file, then the same bits.
# (46 s on 2 cores, 101-180 s with other jobs on them: 15000 steps of 200 layers, three times.)
granwave_script_test(crash_resume_bitwise_2_then_3_ranks parallel/crash_resume_ranks.sh fcc_s_wave_kt02.toml
  LABELS mpi TIMEOUT 300 PROCESSORS 3)

# Output safety under mpirun (issue 15): a second job on the same --out refused on every
# rank, --out naming the input refused, a killed rerun leaving the old file.
granwave_script_test(output_safety_2_and_3_ranks cli/output_safety_ranks.sh fcc_p_wave.toml
  LABELS cli mpi TIMEOUT 240 PROCESSORS 3)

# Write failures injected through the file-size limit (as a full disk fails writes): every
# writing subcommand exits 1 with the reason and leaves no file that claims completeness.
add_test(NAME write_failure_exits_cleanly
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_failure.sh $<TARGET_FILE:granwave>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/write_failure)
set_tests_properties(write_failure_exits_cleanly PROPERTIES
  LABELS cli TIMEOUT 120 PROCESSORS 2
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The eigen layer (PETSc/SLEPc): serial tests, then the same problems on 1-4 ranks.
granwave_test_dir(eigen LIBS granwave_eigen)
file(GLOB _eigen_mpi_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eigen_mpi/*.cpp)
add_executable(test_eigen_parallel ${_eigen_mpi_tests})
target_link_libraries(test_eigen_parallel PRIVATE granwave_eigen GTest::gtest)
target_include_directories(test_eigen_parallel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/eigen)
foreach(ranks 1 2 3 4)
  add_test(NAME eigen_ranks_${ranks}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe
                   ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_eigen_parallel> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(eigen_ranks_${ranks} PROPERTIES
    LABELS "mpi;eigen" TIMEOUT 60 PROCESSORS ${ranks}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
endforeach()
# scripts/eigen_compare.py on small bars made by this build's binary (tests/eigen_compare).
add_test(NAME eigen_compare COMMAND /usr/bin/python3 -m unittest -v test_eigen_compare
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/eigen_compare)
set_tests_properties(eigen_compare PROPERTIES LABELS "eigen;python" TIMEOUT 300
  ENVIRONMENT "GRANWAVE_BINARY=$<TARGET_FILE:granwave>;GRANWAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRANWAVE_WORK=${CMAKE_CURRENT_BINARY_DIR}/eigen_compare_work;PYTHONDONTWRITEBYTECODE=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# An ensemble's averages do not depend on how its ranks are grouped.
granwave_script_test(ensemble_same_for_any_group_size parallel/ensemble_ranks.sh poly_p_wave_da2.toml
  LABELS mpi TIMEOUT 60 PROCESSORS 2)

# The standing-wave job likewise (granwave modes).
granwave_script_test(modes_same_for_any_group_size parallel/modes_ranks.sh standing_waves_poly.toml
  LABELS mpi TIMEOUT 60 PROCESSORS 2)

# Packing files: relaxed the same on 1 and 2 ranks, and loaded (each rank reading its slab)
# the same on 1, 2, 3 and 4, and on 2 resumed on 3. (20 s on 2 quiet cores, 175 s with
# other builds on them.)
granwave_script_test(packing_file_bitwise_1_to_4_ranks parallel/packing_file_ranks.sh poly_p_wave_da2_kt02.toml
  LABELS mpi TIMEOUT 400 PROCESSORS 4)

# A random_loose gas (issue 17): contacts form and particles cross slabs, the same bits on
# 1 and 3 ranks.
granwave_script_test(random_loose_bitwise_1_and_3_ranks parallel/random_loose_ranks.sh random_loose_gas.toml
  LABELS mpi TIMEOUT 60 PROCESSORS 3)

# Walls under MPI (issue 17): a loose frictional gas in six walls, three of them pressed in,
# the same bits on 1, 2, 3 and 4 ranks (7 layers: unequal slabs), /checkpoint included, and
# written on some ranks then resumed on others the same bits as one uninterrupted process.
# (2-4 s each on 2 cores; a minute for 3 ranks while a build busies both cores unless idle
# ranks yield.)
set(_walled_box ${CMAKE_CURRENT_SOURCE_DIR}/parallel/walled_loose_box.toml)
foreach(ranks 1 2 3 4)
  add_test(NAME wall_run_bitwise_${ranks}_ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/wall_ranks.sh $<TARGET_FILE:granwave>
                   ${_walled_box} ranks ${ranks} ${CMAKE_CURRENT_BINARY_DIR}/wall_ranks_${ranks})
  set_tests_properties(wall_run_bitwise_${ranks}_ranks PROPERTIES
    LABELS mpi TIMEOUT 90 PROCESSORS 2
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1")
endforeach()
foreach(pair "2;3" "3;1")
  list(GET pair 0 first)
  list(GET pair 1 second)
  add_test(NAME wall_resume_bitwise_${first}_then_${second}_ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/wall_ranks.sh $<TARGET_FILE:granwave>
                   ${_walled_box} resume ${first} ${second}
                   ${CMAKE_CURRENT_BINARY_DIR}/wall_resume_${first}_${second})
  set_tests_properties(wall_resume_bitwise_${first}_then_${second}_ranks PROPERTIES
    LABELS mpi TIMEOUT 90 PROCESSORS 2
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1")
endforeach()

# Rank-count matrix, random-sleep variants and failures on one rank (issue 14).
include(${CMAKE_CURRENT_SOURCE_DIR}/parallel/rank_matrix.cmake)

# House style (docs/architecture.md "House rules, checked"): every C++ file clang-formatted,
# and the size rules on src/ (files <= 300 lines, functions <= 80 lines but the named hot
# loops). scripts/install-deps.sh installs clang-format.
find_program(GRANWAVE_CLANG_FORMAT NAMES clang-format clang-format-14)
find_package(Python3 COMPONENTS Interpreter)
if(GRANWAVE_CLANG_FORMAT)
  add_test(NAME style_clang_format
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR} ${GRANWAVE_CLANG_FORMAT})
else()
  add_test(NAME style_clang_format COMMAND ${CMAKE_COMMAND} -E echo
           "clang-format not found: bash scripts/install-deps.sh installs it")
  set_tests_properties(style_clang_format PROPERTIES WILL_FAIL TRUE)
endif()
add_test(NAME style_size_rules COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layout.py
         ${PROJECT_SOURCE_DIR})
set_tests_properties(style_clang_format style_size_rules PROPERTIES LABELS style TIMEOUT 120)

# Installing and embedding granwave as a C++ library (examples/consumer).
add_subdirectory(install)

# libFuzzer targets and their regression inputs (GRANWAVE_FUZZ, docs/testing.md).
if(GRANWAVE_FUZZ)
  add_subdirectory(fuzz)
endif()

# Instrumented code (GRANWAVE_SANITIZE, scripts/sanitize.sh) runs several times slower:
# there the TIMEOUT of every test declared in this file is tripled (CMake 3.25 cannot reach
# the tests of subdirectories; theirs are generous already).
if(GRANWAVE_SANITIZE)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_test IN LISTS _tests)
    get_test_property(${_test} TIMEOUT _timeout)
    if(_timeout)
      math(EXPR _timeout "${_timeout} * 3")
      set_tests_properties(${_test} PROPERTIES TIMEOUT ${_timeout})
    endif()
  endforeach()
endif()
