# Tests of the Python tools under scripts/ (Debian's /usr/bin/python3, with matplotlib).
add_test(NAME test_scripts_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py -v)
set_tests_properties(test_scripts_report PROPERTIES TIMEOUT 120 LABELS scripts)
