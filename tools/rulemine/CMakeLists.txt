# rulemine: the rule engine as a host tool (library for the tests, executable for the command line).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(rulemine_lib STATIC csv.cpp generate.cpp mine.cpp)
target_link_libraries(rulemine_lib PUBLIC vertebra_core nlohmann_json::nlohmann_json)
target_include_directories(rulemine_lib PUBLIC ${PROJECT_SOURCE_DIR})
vertebra_strict(rulemine_lib)

add_executable(rulemine main.cpp)
target_link_libraries(rulemine PRIVATE rulemine_lib CLI11::CLI11)
vertebra_strict(rulemine)
