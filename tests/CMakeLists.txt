# Tests are built into a few executables (one per layer) to keep link times low on two cores.
# Labels: `unit` (fast), `validation` (against closed forms / CalculiX; part of the default run
# when they fit the 10-minute budget), `benchmark` (targets only, never run by scripts/test).
add_library(ftb_catch_main STATIC catch_main.cpp)
target_link_libraries(ftb_catch_main PUBLIC Catch2::Catch2)

# ftb_add_catch_tests(TARGET [LABEL label]) — discover Catch2 test cases as ctest tests.
# Test cases tagged [validation] get the `validation` label, the rest `unit`.
function(ftb_add_catch_tests target)
  catch_discover_tests(${target} TEST_SPEC "~[validation]" PROPERTIES LABELS unit)
  catch_discover_tests(${target} TEST_SPEC "[validation]" TEST_PREFIX "validation: "
                       PROPERTIES LABELS validation)
endfunction()

add_subdirectory(core)
add_subdirectory(plugin_api)
add_subdirectory(hosts)
add_subdirectory(plugins)
add_subdirectory(examples)
add_subdirectory(benchmarks)
