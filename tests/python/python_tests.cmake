# The Python module's tests (tests/python/test_*.py, unittest) under Debian's python3: the
# module from the build tree (PYTHONPATH=BUILD/python), compared against the program built here.
# Not the first python3 on PATH (a pyenv one may be): /usr/bin's, which has Debian's NumPy.
find_program(CUTDRIVE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CUTDRIVE_PYTHON3)
  message(STATUS "no /usr/bin/python3: the Python module's tests are not registered")
  return()
endif()
# A sanitizer build's libraries need the sanitizers' runtimes loaded first into python3, which
# is not instrumented: preloaded. Leak detection is off there (the interpreter's own allocations
# at exit would be reported); tests/test_batch_api.c checks the bound functions for leaks.
set(CUTDRIVE_PY_SANITIZER_ENV "${CUTDRIVE_SANITIZER_ENV}")
if(CUTDRIVE_SANITIZE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${asan}" OR NOT IS_ABSOLUTE "${ubsan}")
    message(STATUS "the compiler names no libasan.so/libubsan.so to preload: the Python module's tests are not registered")
    return()
  endif()
  string(REPLACE "detect_leaks=1" "detect_leaks=0" CUTDRIVE_PY_SANITIZER_ENV "${CUTDRIVE_SANITIZER_ENV}")
  set(CUTDRIVE_PY_SANITIZER_ENV "LD_PRELOAD=${asan}:${ubsan};${CUTDRIVE_PY_SANITIZER_ENV}")
endif()
file(GLOB CUTDRIVE_PY_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
foreach(src ${CUTDRIVE_PY_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME python_${name} COMMAND ${CUTDRIVE_PYTHON3} -m unittest -v ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/tests/python;CUTDRIVE_BIN=$<TARGET_FILE:cutdrive>;PYTHONDONTWRITEBYTECODE=1;${CUTDRIVE_PY_SANITIZER_ENV}")
endforeach()
