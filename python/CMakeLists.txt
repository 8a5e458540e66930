# The Python module `candela` (pybind11): python/candela/__init__.py over the extension
# candela._candela (candela_module.cpp), both a client of the public API only. Built into
# build/python/candela, so PYTHONPATH=build/python imports it from the build tree;
# cmake --install puts it in CANDELA_PYTHON_INSTALL_DIR (relative to the prefix).
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${Python3_EXECUTABLE})
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "candela: no pybind11 or Python headers (python3-pybind11, python3-dev): "
                 "the Python module is not built")
  return()
endif()

pybind11_add_module(_candela ${CMAKE_CURRENT_SOURCE_DIR}/candela_module.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/bind_scene_types.cpp)
target_link_libraries(_candela PRIVATE candela_render)
set(candela_python_dir ${CMAKE_BINARY_DIR}/python/candela)
set_target_properties(_candela PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${candela_python_dir})
file(GLOB candela_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/candela/*.py)
set(copied "")
foreach(f IN LISTS candela_python_files)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${candela_python_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${candela_python_dir}/${name}
                     DEPENDS ${f})
  list(APPEND copied ${candela_python_dir}/${name})
endforeach()
add_custom_target(candela_python ALL DEPENDS ${copied} _candela)

set(CANDELA_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS _candela LIBRARY DESTINATION ${CANDELA_PYTHON_INSTALL_DIR}/candela)
install(FILES ${candela_python_files} DESTINATION ${CANDELA_PYTHON_INSTALL_DIR}/candela)

# Not in the sanitizer build: a sanitized module cannot load into an unsanitized interpreter
# (the ASan runtime must come first); the module's code is the API's, tested there.
if(CANDELA_TESTS AND NOT CANDELA_SANITIZE)
  add_test(NAME Python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(Python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CANDELA_EXAMPLES=${CMAKE_SOURCE_DIR}/examples;CANDELA_SHARED_DATA=${CMAKE_SOURCE_DIR}/../shared/data"
    TIMEOUT 600)
endif()
set(CANDELA_LAYERS "${CANDELA_LAYERS}python @public\n" PARENT_SCOPE)
