# libFuzzer targets (tests/fuzz/README.md). Included by the top-level CMakeLists.txt when
# -DCUTDRIVE_FUZZ=ON, after the core targets exist; needs clang (libFuzzer ships with it).
#   fuzz_params: core/params.c (INI loader)    fuzz_csv: core/csv.c (CSV reader)
#   fuzz_case:   all of core/ (cd_case_load on the shipped machine files, no simulation)
#   fuzz_study:  studies/study.c (study loader, grid builder)   fuzz_journal: studies/journal.c
# Each fuzzer compiles the core sources it needs again, with the fuzzer's coverage
# instrumentation and ASan/UBSan. Run them with tests/fuzz/run.sh.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "CUTDRIVE_FUZZ needs clang (configure with CC=clang); fuzz targets not built")
  return()
endif()

set(CUTDRIVE_FUZZ_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz)
set(CUTDRIVE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g -O1)

function(cutdrive_add_fuzzer name)
  add_executable(${name} ${ARGN} ${CUTDRIVE_FUZZ_DIR}/fuzz_common.c)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/core ${CUTDRIVE_FUZZ_DIR}
    ${PROJECT_BINARY_DIR}/generated)
  add_dependencies(${name} cutdrive_build_id)
  target_compile_options(${name} PRIVATE ${CUTDRIVE_FUZZ_FLAGS})
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L
    CUTDRIVE_VERSION="${PROJECT_VERSION}" CD_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data/r130")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

cutdrive_add_fuzzer(fuzz_params ${CUTDRIVE_FUZZ_DIR}/fuzz_params.c ${PROJECT_SOURCE_DIR}/core/params.c
  ${PROJECT_SOURCE_DIR}/core/input_file.c ${PROJECT_SOURCE_DIR}/core/text.c ${PROJECT_SOURCE_DIR}/core/param_catalogue.c)
target_link_libraries(fuzz_params PRIVATE m)

cutdrive_add_fuzzer(fuzz_csv ${CUTDRIVE_FUZZ_DIR}/fuzz_csv.c ${PROJECT_SOURCE_DIR}/core/csv.c
  ${PROJECT_SOURCE_DIR}/core/input_file.c ${PROJECT_SOURCE_DIR}/core/text.c ${PROJECT_SOURCE_DIR}/core/param_catalogue.c)
target_link_libraries(fuzz_csv PRIVATE m)

file(GLOB CUTDRIVE_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.c)
cutdrive_add_fuzzer(fuzz_case ${CUTDRIVE_FUZZ_DIR}/fuzz_case.c ${CUTDRIVE_FUZZ_CORE_SOURCES})
target_link_libraries(fuzz_case PRIVATE ${CUTDRIVE_SUNDIALS_LIBS})

# the study loader and grid builder (studies/study.c, on all of core/ for its case checks) and
# the journal's open/append/reopen (studies/journal.c)
cutdrive_add_fuzzer(fuzz_study ${CUTDRIVE_FUZZ_DIR}/fuzz_study.c ${PROJECT_SOURCE_DIR}/studies/study.c ${CUTDRIVE_FUZZ_CORE_SOURCES})
target_include_directories(fuzz_study PRIVATE ${PROJECT_SOURCE_DIR}/studies ${PROJECT_SOURCE_DIR}/optim)
target_link_libraries(fuzz_study PRIVATE ${CUTDRIVE_SUNDIALS_LIBS})

# (the journal's key names the replicate rule: on all of core/, as fuzz_study)
cutdrive_add_fuzzer(fuzz_journal ${CUTDRIVE_FUZZ_DIR}/fuzz_journal.c ${PROJECT_SOURCE_DIR}/studies/journal.c
  ${CUTDRIVE_FUZZ_CORE_SOURCES})
target_include_directories(fuzz_journal PRIVATE ${PROJECT_SOURCE_DIR}/studies ${PROJECT_SOURCE_DIR}/optim)
target_link_libraries(fuzz_journal PRIVATE m ${CUTDRIVE_SUNDIALS_LIBS})

add_custom_target(fuzzers DEPENDS fuzz_params fuzz_csv fuzz_case fuzz_study fuzz_journal)
