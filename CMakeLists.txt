# cutdrive: batch simulation of roadheader cutting-head drives.
cmake_minimum_required(VERSION 3.18)
project(cutdrive VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# strtok_r, clock_gettime, popen: POSIX.1-2008 on top of strict C11
add_compile_definitions(_POSIX_C_SOURCE=200809L)

option(CUTDRIVE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(CUTDRIVE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
option(CUTDRIVE_MPI "Spread sweeps and optimisations over MPI processes (Open MPI; tests/mpi_sweep.sh)" OFF)

find_package(SUNDIALS 6 REQUIRED)
find_package(NLopt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS C)
# LAPACK (Debian's liblapack-dev): the drivetrain's modal analysis, dsygv and dgeev (core/modes.c)
find_package(LAPACK REQUIRED)
# libzip (Debian's libzip-dev): cutdrive export-fmu packs the FMU's archive (studies/cmd_export_fmu.c)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(Threads REQUIRED)

# Debian's SUNDIALS config exports *_shared targets; give them the plain names.
foreach(comp cvodes arkode nvecserial sunmatrixdense sunlinsoldense sunmatrixband sunlinsolband)
  if(NOT TARGET SUNDIALS::${comp})
    add_library(SUNDIALS::${comp} ALIAS SUNDIALS::${comp}_shared)
  endif()
endforeach()

# CVODES: CVODE plus the quadratures the run integrates its energy flows with; ARKODE: the
# ESDIRK methods of [solver] method = esdirk (core/solver_ark.c)
set(CUTDRIVE_SUNDIALS_LIBS SUNDIALS::cvodes SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixband SUNDIALS::sunlinsolband LAPACK::LAPACK m)

set(CUTDRIVE_WARNINGS -Wall -Wextra -Wshadow -Wpedantic -Wno-unused-parameter)
if(CUTDRIVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the build's identity: a hash of every source (studies/tools/build_id.cmake), in the
# sweep journal's resume key, so no build resumes rows another build computed
file(GLOB CUTDRIVE_ALL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.[ch]
     ${PROJECT_SOURCE_DIR}/optim/*.[ch] ${PROJECT_SOURCE_DIR}/studies/*.[ch])
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/generated/cutdrive_build_id.h
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/generated/cutdrive_build_id.h
          -P ${PROJECT_SOURCE_DIR}/studies/tools/build_id.cmake
  DEPENDS ${CUTDRIVE_ALL_SOURCES} ${PROJECT_SOURCE_DIR}/CMakeLists.txt ${PROJECT_SOURCE_DIR}/studies/tools/build_id.cmake
  COMMENT "build id")
add_custom_target(cutdrive_build_id DEPENDS ${PROJECT_BINARY_DIR}/generated/cutdrive_build_id.h)

# ---- core: models and the simulation engine (no OpenMP, no NLopt, no printing)
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.c)
add_library(cutdrive_core_obj OBJECT ${CORE_SOURCES})
add_dependencies(cutdrive_core_obj cutdrive_build_id)
target_include_directories(cutdrive_core_obj PRIVATE ${PROJECT_BINARY_DIR}/generated)
# the shared library exports only the public API (CD_API in core/cutdrive.h)
set_target_properties(cutdrive_core_obj PROPERTIES C_VISIBILITY_PRESET hidden)
target_include_directories(cutdrive_core_obj PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_compile_options(cutdrive_core_obj PRIVATE ${CUTDRIVE_WARNINGS})
target_compile_definitions(cutdrive_core_obj PRIVATE CUTDRIVE_VERSION="${PROJECT_VERSION}")
target_link_libraries(cutdrive_core_obj PUBLIC ${CUTDRIVE_SUNDIALS_LIBS})

add_library(cutdrive_core STATIC $<TARGET_OBJECTS:cutdrive_core_obj>)
target_include_directories(cutdrive_core PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(cutdrive_core PUBLIC ${CUTDRIVE_SUNDIALS_LIBS})

# The same core as a shared library for other programs (Python ctypes, Julia, test harnesses).
add_library(cutdrive_shared SHARED $<TARGET_OBJECTS:cutdrive_core_obj>)
set_target_properties(cutdrive_shared PROPERTIES OUTPUT_NAME cutdrive)
target_link_libraries(cutdrive_shared PUBLIC ${CUTDRIVE_SUNDIALS_LIBS})

# ---- optim: NLopt drivers
file(GLOB OPTIM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/optim/*.c)
add_library(cutdrive_optim STATIC ${OPTIM_SOURCES})
target_include_directories(cutdrive_optim PUBLIC ${PROJECT_SOURCE_DIR}/optim)
target_compile_options(cutdrive_optim PRIVATE ${CUTDRIVE_WARNINGS})
target_link_libraries(cutdrive_optim PUBLIC cutdrive_core NLopt::nlopt OpenMP::OpenMP_C)

# ---- libcutdrive_batch: many runs at once for programs that drive studies (the Python module):
# the case runner and the design optimiser behind optim/cutdrive_batch.h. It links libcutdrive.so
# for the core (the runner uses only the public API) and exports only what its header declares.
add_library(cutdrive_batch SHARED ${PROJECT_SOURCE_DIR}/optim/batch.c ${PROJECT_SOURCE_DIR}/optim/optimisation.c
  ${PROJECT_SOURCE_DIR}/optim/batch_jobs.c ${PROJECT_SOURCE_DIR}/optim/runner.c
  ${PROJECT_SOURCE_DIR}/optim/replicate_runner.c ${PROJECT_SOURCE_DIR}/optim/design_opt.c)
set_target_properties(cutdrive_batch PROPERTIES C_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN")
target_include_directories(cutdrive_batch PRIVATE ${PROJECT_SOURCE_DIR}/optim ${PROJECT_SOURCE_DIR}/core)
target_compile_options(cutdrive_batch PRIVATE ${CUTDRIVE_WARNINGS})
target_link_libraries(cutdrive_batch PRIVATE cutdrive_shared NLopt::nlopt OpenMP::OpenMP_C)

# ---- the shipped machines' data files, compiled into the program for `cutdrive init`
# (studies/cmd_init.c): every file a case of machine A (r130/) or B (hybrid/) needs, not the
# published targets
set(CUTDRIVE_EMBEDDED_DATA
  r130/machine.ini r130/drivetrain.ini r130/motor.ini r130/motor_catalogue.ini r130/lacing.csv
  r130/startup.ini r130/cutting.ini r130/startup_25Hz.ini r130/cutting_25Hz.ini r130/startup_svpwm.ini
  r130/cutting_svpwm.ini r130/speed_loop_step.ini
  hybrid/machine.ini hybrid/drivetrain.ini hybrid/lacing.csv hybrid/steady.ini hybrid/shock.ini)
list(TRANSFORM CUTDRIVE_EMBEDDED_DATA PREPEND ${PROJECT_SOURCE_DIR}/data/ OUTPUT_VARIABLE CUTDRIVE_EMBEDDED_PATHS)
string(REPLACE ";" "," CUTDRIVE_EMBEDDED_LIST "${CUTDRIVE_EMBEDDED_DATA}")
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/generated/cutdrive_data.c
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/data -DFILES=${CUTDRIVE_EMBEDDED_LIST}
          -DOUT=${PROJECT_BINARY_DIR}/generated/cutdrive_data.c -P ${PROJECT_SOURCE_DIR}/studies/tools/embed_data.cmake
  DEPENDS ${CUTDRIVE_EMBEDDED_PATHS} ${PROJECT_SOURCE_DIR}/studies/tools/embed_data.cmake ${PROJECT_SOURCE_DIR}/CMakeLists.txt
  COMMENT "embedded data files")

# ---- fmu: the FMI 2.0 co-simulation slave (fmu/fmu_slave.c) that `cutdrive export-fmu` packs
# into an FMU as binaries/linux64/NAME.so: the core linked in, only the fmi2* functions exported
add_library(cutdrive_fmu SHARED ${PROJECT_SOURCE_DIR}/fmu/fmu_slave.c ${PROJECT_SOURCE_DIR}/fmu/fmu_variables.c)
set_target_properties(cutdrive_fmu PROPERTIES PREFIX "" OUTPUT_NAME cutdrive_fmu C_VISIBILITY_PRESET hidden
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/fmu/fmi2_exports.map)
target_include_directories(cutdrive_fmu PRIVATE ${PROJECT_SOURCE_DIR}/fmu)
target_compile_options(cutdrive_fmu PRIVATE ${CUTDRIVE_WARNINGS})
target_link_options(cutdrive_fmu PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/fmu/fmi2_exports.map -Wl,--no-undefined)
target_link_libraries(cutdrive_fmu PRIVATE cutdrive_core)

# ---- studies: the command-line program
file(GLOB STUDY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/studies/*.c)
add_executable(cutdrive ${STUDY_SOURCES} ${PROJECT_SOURCE_DIR}/fmu/fmu_variables.c
  ${PROJECT_BINARY_DIR}/generated/cutdrive_data.c)
target_include_directories(cutdrive PRIVATE ${PROJECT_SOURCE_DIR}/studies ${PROJECT_SOURCE_DIR}/fmu)
target_compile_options(cutdrive PRIVATE ${CUTDRIVE_WARNINGS})
target_compile_definitions(cutdrive PRIVATE CUTDRIVE_VERSION="${PROJECT_VERSION}")
target_link_libraries(cutdrive PRIVATE cutdrive_optim cutdrive_core OpenMP::OpenMP_C PkgConfig::LIBZIP)
add_dependencies(cutdrive cutdrive_fmu) # export-fmu packs the slave built beside the program

# ---- the man page and the bash completion, written by the program from its command table
# (studies/cli_commands.c), so that they say what --help says
foreach(doc "cutdrive.1;--man" "cutdrive.bash-completion;--bash-completion")
  list(GET doc 0 out)
  list(GET doc 1 arg)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/${out}
    COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:cutdrive> -DARG=${arg} -DOUT=${PROJECT_BINARY_DIR}/${out}
            -P ${PROJECT_SOURCE_DIR}/studies/tools/cli_doc.cmake
    DEPENDS cutdrive ${PROJECT_SOURCE_DIR}/studies/tools/cli_doc.cmake
    COMMENT "cutdrive help ${arg} > ${out}")
endforeach()
add_custom_target(cutdrive_cli_docs ALL DEPENDS ${PROJECT_BINARY_DIR}/cutdrive.1 ${PROJECT_BINARY_DIR}/cutdrive.bash-completion)

# ---- MPI (optional): sweeps spread over processes under mpirun (optim/runner.h)
if(CUTDRIVE_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_compile_definitions(cutdrive_optim PUBLIC CUTDRIVE_HAVE_MPI)
  target_link_libraries(cutdrive_optim PUBLIC MPI::MPI_C)
  target_compile_definitions(cutdrive PRIVATE CUTDRIVE_HAVE_MPI)
endif()

# ---- install: the library, its header, the program, its man page and bash completion, and a
# pkg-config file
include(GNUInstallDirs)
set_target_properties(cutdrive_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS cutdrive_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/core/cutdrive.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set_target_properties(cutdrive_batch PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS cutdrive_batch LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/optim/cutdrive_batch.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cutdrive RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS cutdrive_fmu LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/cutdrive)
# where an installed cutdrive finds that slave, relative to itself (export-fmu)
file(RELATIVE_PATH CUTDRIVE_FMU_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}/cutdrive")
target_compile_definitions(cutdrive PRIVATE CUTDRIVE_FMU_FROM_BIN="${CUTDRIVE_FMU_FROM_BIN}")
install(FILES ${PROJECT_BINARY_DIR}/cutdrive.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_BINARY_DIR}/cutdrive.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME cutdrive)
file(RELATIVE_PATH CUTDRIVE_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${PROJECT_SOURCE_DIR}/core/cutdrive.pc.in ${PROJECT_BINARY_DIR}/cutdrive.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cutdrive.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- the Python module (python/cutdrive, pure Python over the two libraries through ctypes):
# copied into BUILD/python/cutdrive with a _paths.py that says where the libraries are relative
# to the package (PYTHONPATH=BUILD/python uses the build tree), and installed under Debian's
# P/lib/python3/dist-packages/cutdrive with the relative way to P/lib (no LD_LIBRARY_PATH)
include(${PROJECT_SOURCE_DIR}/python/python.cmake)

# ---- tests
enable_testing()
include(${PROJECT_SOURCE_DIR}/tests/tests.cmake)
if(CUTDRIVE_FUZZ)
  include(${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz.cmake)
endif()

# ---- benchmarks: `cmake --build build --target bench` (with CUTDRIVE_BASELINE=OTHER/cutdrive and
# CUTDRIVE_BASELINE_DIR=ITS_CHECKOUT in the environment: beside that build, into reports/bench)
add_custom_target(bench
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench.sh $<TARGET_FILE:cutdrive>
  DEPENDS cutdrive
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  USES_TERMINAL)
