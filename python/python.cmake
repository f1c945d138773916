# The Python module's build-tree copy, its install rules and its _paths.py (included from the
# top-level CMakeLists.txt after the install rules' GNUInstallDirs).
set(CUTDRIVE_PYTHON_DIR lib/python3/dist-packages CACHE STRING
    "where cmake --install puts the Python package, relative to the prefix (Debian's layout)")
file(GLOB CUTDRIVE_PY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/cutdrive/*.py)
set(CUTDRIVE_PY_BUILD ${PROJECT_BINARY_DIR}/python/cutdrive)
set(CUTDRIVE_PY_COPIES)
foreach(src ${CUTDRIVE_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${CUTDRIVE_PY_BUILD}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${CUTDRIVE_PY_BUILD}/${name}
    DEPENDS ${src} COMMENT "python/cutdrive/${name}")
  list(APPEND CUTDRIVE_PY_COPIES ${CUTDRIVE_PY_BUILD}/${name})
endforeach()
# _paths.py: the libraries' folder relative to the package's, in the build tree and installed
set(CUTDRIVE_PY_LIBDIR ../..)
configure_file(${PROJECT_SOURCE_DIR}/python/_paths.py.in ${CUTDRIVE_PY_BUILD}/_paths.py @ONLY)
file(RELATIVE_PATH CUTDRIVE_PY_LIBDIR "/p/${CUTDRIVE_PYTHON_DIR}/cutdrive" "/p/${CMAKE_INSTALL_LIBDIR}")
configure_file(${PROJECT_SOURCE_DIR}/python/_paths.py.in ${PROJECT_BINARY_DIR}/python/installed_paths.py @ONLY)
add_custom_target(cutdrive_python ALL DEPENDS ${CUTDRIVE_PY_COPIES} cutdrive_shared cutdrive_batch)
install(FILES ${CUTDRIVE_PY_SOURCES} DESTINATION ${CUTDRIVE_PYTHON_DIR}/cutdrive)
install(FILES ${PROJECT_BINARY_DIR}/python/installed_paths.py DESTINATION ${CUTDRIVE_PYTHON_DIR}/cutdrive RENAME _paths.py)
