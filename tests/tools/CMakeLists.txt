# Tools suite: every executable under tools/ answers --help (help_test.py says what is checked).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME tools.help COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/help_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.help PROPERTIES LABELS tools TIMEOUT 120)
# tools/decision-stats counts a decisions.csv as documented and refuses malformed ones (decision_stats_test.py).
add_test(NAME tools.decision_stats
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/decision_stats_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.decision_stats PROPERTIES LABELS tools TIMEOUT 120)
