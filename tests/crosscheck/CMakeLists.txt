find_program(LAMMPS_EXECUTABLE NAMES lmp lmp_serial)

# Cross-checks against LAMMPS (validation.md, "Cross-check against an independent code";
# docs/crosscheck-lammps.md). The driver script needs h5py and numpy, which Debian's
# python has; a python found elsewhere on PATH may lack them.
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

# One ctest per case of crosscheck_cases.py; the name is crosscheck_lammps_<case>
# (crosscheck_lammps_p_wave is the original frictionless P-wave check).
set(GRANWAVE_CROSSCHECK_CASES
    p_wave s_wave r_wave s_wave_sliding hertz_p_wave dashpot_s_wave background_p_wave
    background_rotation
    poly_p_wave poly_s_wave wall_p_wave wall_s_wave)
set(GRANWAVE_CROSSCHECK_POLY_CASES poly_p_wave poly_s_wave)
set(CROSSCHECK_PACKING ${CMAKE_CURRENT_BINARY_DIR}/poly_da2_packing.h5)

if(LAMMPS_EXECUTABLE AND DEBIAN_PYTHON)
  set(driver ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lammps_crosscheck.py
      --granwave $<TARGET_FILE:granwave> --lammps ${LAMMPS_EXECUTABLE})

  # The relaxed polydisperse packing, made once for both polydisperse cases (a fixture,
  # so that ctest -j does not relax it twice at the same time). FIRE: far fewer steps
  # than the damped relaxation, and the packing is frictionless, so no tangential
  # springs are stored, which a LAMMPS data file could not carry (docs/crosscheck-lammps.md).
  # E_kin/E_pot < 1e-14 (about 1 s) leaves far less residual motion than the usual 1e-7.
  add_test(NAME crosscheck_lammps_poly_packing
           COMMAND $<TARGET_FILE:granwave> relax ${PROJECT_SOURCE_DIR}/inputs/poly_p_wave_da2.toml
                   --set relax.method=fire --set relax.ekin_epot_ratio=1e-14
                   --out ${CROSSCHECK_PACKING})
  set_tests_properties(crosscheck_lammps_poly_packing PROPERTIES
                       LABELS crosscheck FIXTURES_SETUP crosscheck_poly_packing TIMEOUT 600)

  foreach(case IN LISTS GRANWAVE_CROSSCHECK_CASES)
    set(extra)
    if(case IN_LIST GRANWAVE_CROSSCHECK_POLY_CASES)
      set(extra --packing ${CROSSCHECK_PACKING})
    endif()
    add_test(NAME crosscheck_lammps_${case}
             COMMAND ${driver} --case ${case} ${extra}
                     --workdir ${CMAKE_CURRENT_BINARY_DIR}/lammps_${case})
    set_tests_properties(crosscheck_lammps_${case} PROPERTIES LABELS crosscheck TIMEOUT 600)
    if(case IN_LIST GRANWAVE_CROSSCHECK_POLY_CASES)
      set_tests_properties(crosscheck_lammps_${case} PROPERTIES
                           FIXTURES_REQUIRED crosscheck_poly_packing)
    endif()
  endforeach()

  # The acceptance pair for friction: the sticking S wave also at half the time step.
  # A difference left at O(dt) would halve here; round-off does not.
  add_test(NAME crosscheck_lammps_s_wave_dt1e-7
           COMMAND ${driver} --case s_wave --set run.dt=1.0e-7
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/lammps_s_wave_dt1e-7)
  set_tests_properties(crosscheck_lammps_s_wave_dt1e-7 PROPERTIES
                       LABELS crosscheck TIMEOUT 600)
elseif(NOT LAMMPS_EXECUTABLE)
  message(STATUS "LAMMPS (lmp, lmp_serial) not found: the crosscheck_lammps_* tests are skipped")
else()
  message(STATUS "/usr/bin/python3 not found: the crosscheck_lammps_* tests are skipped")
endif()
