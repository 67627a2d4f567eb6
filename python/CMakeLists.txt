# The `manitour` Python module (issue 13): a pybind11 extension `manitour._manitour` plus the
# pure-Python package in python/manitour/ (the sweep), laid out in ${PROJECT_BINARY_DIR}/python so
# that PYTHONPATH=build/python imports it from the build tree; `cmake --install` puts the same
# package under MANITOUR_PYTHON_INSTALL_DIR.
#
# Debian's python3-* packages are built for /usr/bin/python3; a pyenv or conda python3 earlier on
# PATH would not find them, so the interpreter is /usr/bin/python3 unless Python3_EXECUTABLE says
# otherwise.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the manitour module")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(MANITOUR_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
file(GLOB py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(manitour_python MODULE NO_EXTRAS ${py_srcs})  # no LTO: a quick link
set_target_properties(manitour_python PROPERTIES
  OUTPUT_NAME _manitour
  LIBRARY_OUTPUT_DIRECTORY ${MANITOUR_PYTHON_DIR}/manitour)
target_link_libraries(manitour_python PRIVATE manitour_sim manitour_planner)
target_include_directories(manitour_python PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(manitour_python PRIVATE MANITOUR_VERSION="${PROJECT_VERSION}")

# The pure-Python files, copied beside the extension (a build step, so edits are picked up).
file(GLOB py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/manitour/*.py)
set(py_outputs "")
foreach(f ${py_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${MANITOUR_PYTHON_DIR}/manitour/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${MANITOUR_PYTHON_DIR}/manitour/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND py_outputs ${MANITOUR_PYTHON_DIR}/manitour/${name})
endforeach()
add_custom_target(manitour_python_files ALL DEPENDS ${py_outputs})
add_dependencies(manitour_python manitour_python_files)

set(MANITOUR_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE PATH
    "Where `cmake --install` puts the manitour package (relative to the prefix)")
install(TARGETS manitour_python LIBRARY DESTINATION ${MANITOUR_PYTHON_INSTALL_DIR}/manitour)
install(FILES ${py_files} DESTINATION ${MANITOUR_PYTHON_INSTALL_DIR}/manitour)

# ---- Tests: pytest under ctest, and the notebook-style example ---------------------------------
# Each test file is one ctest entry, run from the source folder with the build tree's package.
set(py_test_env "PYTHONPATH=${MANITOUR_PYTHON_DIR}" "MANITOUR_BINARY_DIR=${PROJECT_BINARY_DIR}"
                "MANITOUR_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")
file(GLOB py_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
foreach(t ${py_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${py_test_env}" TIMEOUT 300)
endforeach()
file(GLOB py_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.py)
foreach(e ${py_examples})
  get_filename_component(name ${e} NAME_WE)
  add_test(NAME python.example.${name}
           COMMAND ${Python3_EXECUTABLE} ${e} --out ${PROJECT_BINARY_DIR}/examples/${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example.${name} PROPERTIES ENVIRONMENT "${py_test_env};MPLBACKEND=Agg"
                       TIMEOUT 300)
endforeach()
