# Host tools built with the project (scripts such as tools/test and tools/vcan-run need no build).
add_subdirectory(rulemine)
