find_program(LAMMPS_EXECUTABLE NAMES lmp lmp_serial)

# Cross-check against LAMMPS (validation.md, "Cross-check against an independent code";
# docs/crosscheck-lammps.md). The driver script needs h5py and numpy, which Debian's
# python has; a python found elsewhere on PATH may lack them.
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

if(LAMMPS_EXECUTABLE AND DEBIAN_PYTHON)
  add_test(NAME crosscheck_lammps_p_wave
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lammps_crosscheck.py
                   --granwave $<TARGET_FILE:granwave>
                   --input ${CMAKE_SOURCE_DIR}/inputs/fcc_p_wave.toml
                   --lammps ${LAMMPS_EXECUTABLE}
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/lammps_p_wave)
  set_tests_properties(crosscheck_lammps_p_wave PROPERTIES
                       LABELS crosscheck
                       TIMEOUT 600)
elseif(NOT LAMMPS_EXECUTABLE)
  message(STATUS "LAMMPS (lmp, lmp_serial) not found: crosscheck_lammps_p_wave skipped")
else()
  message(STATUS "/usr/bin/python3 not found: crosscheck_lammps_p_wave skipped")
endif()
