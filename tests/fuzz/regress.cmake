# Replays tests/fuzz/regressions/ through the fuzz targets' checks in the normal test suite
# (no clang or libFuzzer needed). Included from tests/tests.cmake.
add_executable(fuzz_regress ${PROJECT_SOURCE_DIR}/tests/fuzz/regress.c
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_params.c ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_csv.c
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_case.c ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_common.c
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_study.c ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_journal.c
  ${PROJECT_SOURCE_DIR}/studies/study.c ${PROJECT_SOURCE_DIR}/studies/journal.c)
target_include_directories(fuzz_regress PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_SOURCE_DIR}/studies
  ${PROJECT_SOURCE_DIR}/optim)
target_compile_options(fuzz_regress PRIVATE ${CUTDRIVE_WARNINGS})
target_compile_definitions(fuzz_regress PRIVATE CD_FUZZ_REGRESS
  CD_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data/r130")
target_link_libraries(fuzz_regress PRIVATE cutdrive_core)
add_test(NAME fuzz_regress COMMAND fuzz_regress ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# pass/fail by exit status (a PASS_REGULAR_EXPRESSION would hide a leak report at exit)
