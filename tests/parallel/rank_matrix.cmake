# The rank-count matrix (issue 14): `granwave run` under mpirun -n 1 to 7 must end and give
# the one-process run file, bit for bit. A branch towards a collective taken by some ranks
# only (a sample batch filling at a different sample on a rank with fewer layers) hangs,
# and the TIMEOUT turns the hang into a failure within a minute.
#
# The quick matrix runs in every ctest: bars of 47 layers, so that ranks hold different
# numbers of layers on 2 to 7 ranks, with GRANWAVE_SAMPLE_BATCH_BYTES set so that a batch
# holds about as many samples as the largest slab has layers (a capacity that followed each
# rank's own layer count would then differ between ranks and fill within the first 25
# samples, long before rank 0's once-a-second write), checkpoints and snapshots on.
# The full matrix (label rank_matrix, `bash scripts/rank-matrix.sh`) runs the shipped
# inputs unchanged; it is registered for the configuration RankMatrix only, so a plain
# ctest leaves it out.
set(_matrix_script ${CMAKE_CURRENT_SOURCE_DIR}/parallel/rank_matrix.sh)
set(_matrix_work ${CMAKE_CURRENT_BINARY_DIR}/rank_matrix)
set(_matrix_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_mpi_yield_when_idle=1)
set(_matrix_layers 47)
set(_matrix_sets --set packing.layers=${_matrix_layers} --set run.duration=2e-4
    --set output.checkpoint_every=97 --set output.snapshot_every=13)

# granwave_rank_matrix(NAME INPUT FILE RANKS N... [FULL [BATCHES LAYERS]] [JITTER US]
#                      [PACKING ON] [TIMEOUT S]): NAME_serial makes the reference,
# NAME_N_ranks compare; FULL runs the input unchanged, with BATCHES in small batches too.
function(granwave_rank_matrix name)
  cmake_parse_arguments(M "FULL" "INPUT;JITTER;PACKING;TIMEOUT;BATCHES" "RANKS" ${ARGN})
  set(work ${_matrix_work}/${name})
  set(config)
  set(labels mpi rank_matrix_quick)
  set(sets ${_matrix_sets})
  set(layers ${_matrix_layers})
  if(M_BATCHES)
    set(layers ${M_BATCHES})
  endif()
  if(M_FULL)
    set(config CONFIGURATIONS RankMatrix)
    set(labels mpi rank_matrix)
    set(sets)
  endif()
  set(setup)
  if(M_PACKING)
    # A relaxed polydisperse packing, saved once and loaded by every run of the matrix.
    add_test(NAME ${name}_relax ${config}
             COMMAND ${_matrix_script} relax $<TARGET_FILE:granwave> ${M_INPUT}
                     ${work}/packing.h5 ${sets})
    set_tests_properties(${name}_relax PROPERTIES LABELS "${labels}" TIMEOUT ${M_TIMEOUT}
                         FIXTURES_SETUP ${name}_packing)
    list(APPEND sets --set packing.type=\"file\" --set "packing.path=\"${work}/packing.h5\""
         --set relax.enabled=false)
    set(setup ${name}_packing)
  endif()
  add_test(NAME ${name}_serial ${config}
           COMMAND ${_matrix_script} serial $<TARGET_FILE:granwave> ${M_INPUT} ${work}/serial.h5
                   ${sets})
  set_tests_properties(${name}_serial PROPERTIES LABELS "${labels}" TIMEOUT ${M_TIMEOUT}
                       FIXTURES_SETUP ${name} FIXTURES_REQUIRED "${setup}")
  foreach(ranks ${M_RANKS})
    set(env ${_matrix_env})
    if(NOT M_FULL OR M_BATCHES)
      # About as many samples per batch as the largest slab (h layers) has layers:
      # h (h - 1) rows of 17 fields of 8 bytes give h - 1 samples there, h one layer down.
      math(EXPR h "(${layers} + ${ranks} - 1) / ${ranks}")
      math(EXPR bytes "136 * ${h} * (${h} - 1)")
      list(APPEND env GRANWAVE_SAMPLE_BATCH_BYTES=${bytes})
      # Checkpoints in pieces of 1009 rows per rank (many collective writes, ranks with
      # different rows per piece) must give the serial run's one-piece checkpoint.
      list(APPEND env GRANWAVE_CHECKPOINT_PIECE_ROWS=1009)
    endif()
    if(M_JITTER)
      list(APPEND env GRANWAVE_DEBUG_JITTER=${M_JITTER})
    endif()
    set(test ${name}_${ranks}_ranks)
    add_test(NAME ${test} ${config}
             COMMAND ${_matrix_script} ranks $<TARGET_FILE:granwave> ${M_INPUT} ${ranks}
                     ${work}/serial.h5 ${work}/ranks${ranks}.h5 ${sets})
    set_tests_properties(${test} PROPERTIES LABELS "${labels}" TIMEOUT ${M_TIMEOUT}
                         PROCESSORS 2 FIXTURES_REQUIRED ${name} ENVIRONMENT "${env}")
  endforeach()
endfunction()

set(_inputs ${PROJECT_SOURCE_DIR}/inputs)
granwave_rank_matrix(rank_matrix_p INPUT ${_inputs}/fcc_p_wave.toml RANKS 1 2 3 4 5 6 7
                     TIMEOUT 60)
granwave_rank_matrix(rank_matrix_p_jitter INPUT ${_inputs}/fcc_p_wave.toml RANKS 3 5 7
                     JITTER 300 TIMEOUT 60)
granwave_rank_matrix(rank_matrix_s INPUT ${_inputs}/fcc_s_wave_kt02.toml RANKS 2 4 6
                     TIMEOUT 60)
granwave_rank_matrix(rank_matrix_s_jitter INPUT ${_inputs}/fcc_s_wave_kt02.toml RANKS 3 5 7
                     JITTER 300 TIMEOUT 60)
granwave_rank_matrix(rank_matrix_poly INPUT ${_inputs}/poly_p_wave_da2.toml RANKS 2 3 5 6
                     PACKING ON TIMEOUT 60)
granwave_rank_matrix(rank_matrix_poly_jitter INPUT ${_inputs}/poly_p_wave_da2.toml RANKS 4 7
                     PACKING ON JITTER 300 TIMEOUT 60)

# The full matrix: the shipped inputs as they are (200 layers, 1500 samples in 4 MiB
# batches), 1 to 7 ranks, with and without random sleeps of up to 2 ms. Timeouts: 3x the
# slowest of each kind on a 2-core machine (5-25 s each, 20-41 s with sleeps), 60 s at least.
set(_full_ranks 1 2 3 4 5 6 7)
granwave_rank_matrix(rank_matrix_full_p INPUT ${_inputs}/fcc_p_wave.toml RANKS ${_full_ranks}
                     FULL TIMEOUT 60)
granwave_rank_matrix(rank_matrix_full_s INPUT ${_inputs}/fcc_s_wave_kt02.toml
                     RANKS ${_full_ranks} FULL TIMEOUT 75)
granwave_rank_matrix(rank_matrix_full_poly INPUT ${_inputs}/poly_p_wave_da2.toml
                     RANKS ${_full_ranks} FULL PACKING ON TIMEOUT 60)
# On this machine rank 0's once-a-second write comes before a 4 MiB batch fills (about 200
# samples a second against 460 per batch), which hid the hang of issue 14 here; batches of
# about h samples fill first on any machine.
granwave_rank_matrix(rank_matrix_full_p_batches INPUT ${_inputs}/fcc_p_wave.toml
                     RANKS ${_full_ranks} FULL BATCHES 200 TIMEOUT 60)
granwave_rank_matrix(rank_matrix_full_p_jitter INPUT ${_inputs}/fcc_p_wave.toml
                     RANKS ${_full_ranks} FULL JITTER 1 TIMEOUT 120)
granwave_rank_matrix(rank_matrix_full_s_jitter INPUT ${_inputs}/fcc_s_wave_kt02.toml
                     RANKS ${_full_ranks} FULL JITTER 1 TIMEOUT 120)
granwave_rank_matrix(rank_matrix_full_poly_jitter INPUT ${_inputs}/poly_p_wave_da2.toml
                     RANKS ${_full_ranks} FULL PACKING ON JITTER 1 TIMEOUT 120)

# A failure on one rank only ends the whole job with its message and exit status.
set(_fails ${CMAKE_CURRENT_SOURCE_DIR}/parallel/one_rank_fails.sh)
add_test(NAME one_rank_runtime_failure_3_ranks
         COMMAND ${_fails} $<TARGET_FILE:granwave> ${_inputs}/fcc_p_wave.toml 3 1:200 1
                 "runtime failure (rank 1): GRANWAVE_DEBUG_FAIL: failing at step 200"
                 ${_matrix_work}/runtime_failure)
add_test(NAME one_rank_input_error_4_ranks
         COMMAND ${_fails} $<TARGET_FILE:granwave> ${_inputs}/fcc_p_wave.toml 4 3:200:input 2
                 "input error (rank 3):" ${_matrix_work}/input_error)
set_tests_properties(one_rank_runtime_failure_3_ranks one_rank_input_error_4_ranks PROPERTIES
  LABELS mpi TIMEOUT 60 PROCESSORS 2 ENVIRONMENT "${_matrix_env}")
