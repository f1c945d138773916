# The Python module's tests (tests/python/test_*.py, unittest) under Debian's python3: the
# module from the build tree (PYTHONPATH=BUILD/python), compared against the program built here.
# Not the first python3 on PATH (a pyenv one may be): /usr/bin's, which has Debian's NumPy.
find_program(CUTDRIVE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CUTDRIVE_PYTHON3)
  message(STATUS "no /usr/bin/python3: the Python module's tests are not registered")
  return()
endif()
file(GLOB CUTDRIVE_PY_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
foreach(src ${CUTDRIVE_PY_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME python_${name} COMMAND ${CUTDRIVE_PYTHON3} -m unittest -v ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/tests/python;CUTDRIVE_BIN=$<TARGET_FILE:cutdrive>;PYTHONDONTWRITEBYTECODE=1;${CUTDRIVE_SANITIZER_ENV}")
endforeach()
