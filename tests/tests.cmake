# One test program per module (tests/test_<module>.c); each links the core and optim libraries
# and runs from the repository root so that data/ paths resolve.
# Sanitizer builds: any report exits with 86 (testkit.h TK_SANITIZER_EXIT), never with a status a
# test expects of a failing run (1, 2, 3); leaks are reports too.
if(CUTDRIVE_SANITIZE)
  set(CUTDRIVE_SANITIZER_ENV "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:exitcode=86;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=86;CUTDRIVE_SANITIZED=1")
else()
  set(CUTDRIVE_SANITIZER_ENV "")
endif()
file(GLOB CUTDRIVE_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.c)
foreach(src ${CUTDRIVE_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${PROJECT_SOURCE_DIR}/tests/testkit.c)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${CUTDRIVE_WARNINGS})
  target_link_libraries(${name} PRIVATE cutdrive_optim cutdrive_core OpenMP::OpenMP_C)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "CUTDRIVE_BIN=$<TARGET_FILE:cutdrive>;CUTDRIVE_SHARED=${PROJECT_SOURCE_DIR}/../shared;${CUTDRIVE_SANITIZER_ENV}")
endforeach()

# The FMU importer (tests/test_fmu.c): it unpacks the FMU with libzip and dlopens its slave.
target_sources(test_fmu PRIVATE ${PROJECT_SOURCE_DIR}/tests/fmu_importer.c)
target_include_directories(test_fmu PRIVATE ${PROJECT_SOURCE_DIR}/fmu)
target_link_libraries(test_fmu PRIVATE PkgConfig::LIBZIP Threads::Threads ${CMAKE_DL_LIBS})
add_dependencies(test_fmu cutdrive cutdrive_fmu)

# The library example of docs/: built against the shared library and the public header only.
add_executable(library_example ${PROJECT_SOURCE_DIR}/docs/library_example.c)
target_include_directories(library_example PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(library_example PRIVATE cutdrive_shared)
add_test(NAME library_example COMMAND library_example WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(library_example PROPERTIES PASS_REGULAR_EXPRESSION "mean motor torque [0-9.]+ N m")

# The installed library: pkg-config, the example against it, and no internal symbol exported.
add_test(NAME install_check COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install_check.sh ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(install_check PROPERTIES ENVIRONMENT "${CUTDRIVE_SANITIZER_ENV}")

# The report on a machine of one's own (another motor, no published figures): no R-130 number in
# it. Four studies of the report (~1.5 min): not in the sanitizer builds.
if(NOT CUTDRIVE_SANITIZE)
  add_test(NAME report_own_machine COMMAND bash ${PROJECT_SOURCE_DIR}/tests/report_own_machine.sh $<TARGET_FILE:cutdrive>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# Every input that once crashed a fuzz target, replayed in the normal suite.
include(${PROJECT_SOURCE_DIR}/tests/fuzz/regress.cmake)

# The MPI runner: built and tested only with -DCUTDRIVE_MPI=ON (tests/run.sh does that in build-mpi/).
if(CUTDRIVE_MPI)
  add_test(NAME mpi_sweep COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi_sweep.sh $<TARGET_FILE:cutdrive>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# The Python module (python/cutdrive): its unittest suites, against the program
include(${PROJECT_SOURCE_DIR}/tests/python/python_tests.cmake)
