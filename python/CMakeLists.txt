# The Python package `rcac` (docs/CROSS_CHECK.md, "The Python module"): the pure-Python files of
# python/rcac and the pybind11 extension rcac._core, which calls the functions the rcac commands
# call. Built only when Debian's python3-dev and pybind11-dev are found (scripts/setup.sh).
#
# The Debian interpreter /usr/bin/python3 is preferred over a python3 earlier on PATH (pyenv, venv),
# which has neither NumPy nor the Debian site directories.
if(RCAC_SANITIZE)  # an instrumented extension would need the sanitizers preloaded into python3
  message(STATUS "rcac: RCAC_SANITIZE=ON; the Python module is not built")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "rcac: python3-dev or pybind11-dev not found; the Python module is not built")
  return()
endif()
message(STATUS "rcac: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# The static libraries that go into the shared object are position-independent in every build
# (the top-level CMakeLists.txt), so that this module needs no second compilation of them.

# The package in the build tree: build/python/rcac/, importable with PYTHONPATH=build/python.
set(RCAC_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(rcac_python_core MODULE src/rcac_module.cpp)
target_link_libraries(rcac_python_core PRIVATE rcac_engine)
set_target_properties(rcac_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${RCAC_PYTHON_BUILD_DIR}/rcac)

file(GLOB_RECURSE RCAC_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/rcac
     ${CMAKE_CURRENT_SOURCE_DIR}/rcac/*.py)
set(RCAC_PYTHON_COPIES)
foreach(f ${RCAC_PYTHON_FILES})
  add_custom_command(OUTPUT ${RCAC_PYTHON_BUILD_DIR}/rcac/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/rcac/${f} ${RCAC_PYTHON_BUILD_DIR}/rcac/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rcac/${f})
  list(APPEND RCAC_PYTHON_COPIES ${RCAC_PYTHON_BUILD_DIR}/rcac/${f})
endforeach()
add_custom_target(rcac_python ALL DEPENDS ${RCAC_PYTHON_COPIES} rcac_python_core)

# Installed where the Debian python3 looks under the prefix: PREFIX/lib/python3.X/dist-packages is on
# its path for /usr/local and for /usr; any other prefix needs PYTHONPATH set to it.
set(RCAC_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "where cmake --install puts the Python package rcac, relative to the prefix")
install(TARGETS rcac_python_core LIBRARY DESTINATION ${RCAC_PYTHON_INSTALL_DIR}/rcac)
install(DIRECTORY rcac/ DESTINATION ${RCAC_PYTHON_INSTALL_DIR}/rcac FILES_MATCHING PATTERN "*.py"
        PATTERN "__pycache__" EXCLUDE)

# Tests (label "python", in the default suite): the module against the rcac executable, the
# strategies, and examples/python-crosscheck with its wrong variant.
set(RCAC_PYTHON_TEST_ENV PYTHONPATH=${RCAC_PYTHON_BUILD_DIR} RCAC_EXECUTABLE=$<TARGET_FILE:rcac>
    RCAC_SOURCE_DIR=${CMAKE_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1)
file(GLOB RCAC_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(t ${RCAC_PYTHON_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python_${name} COMMAND ${Python3_EXECUTABLE} -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_${name} PROPERTIES LABELS "python" ENVIRONMENT "${RCAC_PYTHON_TEST_ENV}" TIMEOUT 300)
endforeach()
set(RCAC_CROSSCHECK_DIR ${CMAKE_SOURCE_DIR}/examples/python-crosscheck)
add_test(NAME python_crosscheck COMMAND ${Python3_EXECUTABLE} -m unittest -v test_crosscheck
         WORKING_DIRECTORY ${RCAC_CROSSCHECK_DIR})
add_test(NAME python_crosscheck_wrong_variant
         COMMAND ${Python3_EXECUTABLE} ${RCAC_CROSSCHECK_DIR}/check_wrong_variant.py)
set_tests_properties(python_crosscheck python_crosscheck_wrong_variant PROPERTIES
                     LABELS "python" ENVIRONMENT "${RCAC_PYTHON_TEST_ENV}" TIMEOUT 300)
add_test(NAME python_install COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_install.py
         ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${RCAC_PYTHON_INSTALL_DIR})
set_tests_properties(python_install PROPERTIES LABELS "python" TIMEOUT 300)
