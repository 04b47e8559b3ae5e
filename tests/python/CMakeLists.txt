# The Python package granwave and granwave-plot (docs/python.md), run with Debian's
# /usr/bin/python3 on files of every kind that the fixture makes with this build's binary.
set(_files ${CMAKE_CURRENT_BINARY_DIR}/files)
add_test(NAME python_make_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_files.sh $<TARGET_FILE:granwave>
                 ${PROJECT_SOURCE_DIR} ${_files})
set_tests_properties(python_make_files PROPERTIES FIXTURES_SETUP python_files
                     LABELS python TIMEOUT 180)
foreach(name open netcdf plot)
  add_test(NAME python_${name}
           COMMAND /usr/bin/python3 -m unittest -v test_${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES FIXTURES_REQUIRED python_files LABELS python
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;GRANWAVE_TEST_FILES=${_files};GRANWAVE_PLOT=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/granwave-plot")
endforeach()
# scripts/poly_spectra.py (the polydisperse ensemble measures) on synthetic images
add_test(NAME python_poly_spectra
         COMMAND /usr/bin/python3 -m unittest -v test_poly_spectra
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_poly_spectra PROPERTIES LABELS python TIMEOUT 120)
