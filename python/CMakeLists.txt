# The Python module `brepscope` (pybind11): the package directory in the build tree holds the
# compiled `_brepscope` and the package's Python files, so PYTHONPATH=<build>/python imports
# it as it is.

# Debian's pybind11, NumPy and Dask are installed for the system interpreter; a pyenv or
# virtualenv python3 earlier in PATH would be found first and lack them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(BREPSCOPE_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/brepscope)
pybind11_add_module(_brepscope MODULE module.cpp)
target_link_libraries(_brepscope PRIVATE brepscope_cli_commands nlohmann_json::nlohmann_json)
set_target_properties(_brepscope PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BREPSCOPE_PYTHON_PACKAGE})
brepscope_set_warnings(_brepscope)

set(BREPSCOPE_PYTHON_SOURCES __init__.py __main__.py dask.py)
foreach(f ${BREPSCOPE_PYTHON_SOURCES})
  configure_file(brepscope/${f} ${BREPSCOPE_PYTHON_PACKAGE}/${f} COPYONLY)
endforeach()
# Where the workers' `brepscope` program is, when BREPSCOPE_EXE does not say.
file(GENERATE OUTPUT ${BREPSCOPE_PYTHON_PACKAGE}/_paths.py
     CONTENT "BREPSCOPE_EXE = \"$<TARGET_FILE:brepscope>\"\n")
add_dependencies(_brepscope brepscope)

# Debian's interpreter reads <prefix>/lib/python3/dist-packages.
set(BREPSCOPE_PYTHON_INSTALL_DIR lib/python3/dist-packages/brepscope CACHE STRING
    "Where the Python package is installed, relative to the prefix")
install(TARGETS _brepscope LIBRARY DESTINATION ${BREPSCOPE_PYTHON_INSTALL_DIR})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/brepscope/__init__.py
              ${CMAKE_CURRENT_SOURCE_DIR}/brepscope/__main__.py
              ${CMAKE_CURRENT_SOURCE_DIR}/brepscope/dask.py
        DESTINATION ${BREPSCOPE_PYTHON_INSTALL_DIR})
# Installed, the program is found from the package's own place (any --prefix).
file(RELATIVE_PATH BREPSCOPE_PYTHON_TO_BIN /prefix/${BREPSCOPE_PYTHON_INSTALL_DIR}
     /prefix/${CMAKE_INSTALL_BINDIR}/brepscope)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/installed_paths.py
     CONTENT "import os\n\nBREPSCOPE_EXE = os.path.normpath(os.path.join(os.path.dirname(__file__), \"${BREPSCOPE_PYTHON_TO_BIN}\"))\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/installed_paths.py
        DESTINATION ${BREPSCOPE_PYTHON_INSTALL_DIR} RENAME _paths.py)

if(BREPSCOPE_BUILD_TESTS)
  add_test(NAME "python: pytest"
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties("python: pytest" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};BREPSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR};BREPSCOPE_EXE=$<TARGET_FILE:brepscope>"
    TIMEOUT 300)
endif()
