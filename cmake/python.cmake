# The Python module `replan` (python/): pybind11 bindings over the libraries plus pure-Python
# helpers (plotting, results tables). REPLAN_WITH_PYTHON: AUTO (default) builds it when Debian's
# python3-dev, pybind11-dev and python3-numpy are found, ON requires them, OFF leaves it out.
# The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE says otherwise: another
# python3 first on PATH (pyenv, conda) has neither Debian's numpy nor its site directory.
# In the build tree the package is <build>/python/replan (PYTHONPATH=<build>/python);
# `cmake --install` puts it into REPLAN_PYTHON_INSTALL_DIR under the prefix. Sets
# REPLAN_PYTHON_ENABLED. Included after every library target is defined.
set(REPLAN_WITH_PYTHON AUTO CACHE STRING "The Python module (AUTO, ON or OFF; needs python3-dev, pybind11-dev, python3-numpy)")
set_property(CACHE REPLAN_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(REPLAN_PYTHON_ENABLED OFF)
replan_feature_mode(REPLAN_WITH_PYTHON _replan_python_mode)

set(_replan_python_missing "")
if(NOT _replan_python_mode STREQUAL "OFF")
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(NOT Python_FOUND)
    set(_replan_python_missing "python3-dev (Python headers for ${Python_EXECUTABLE})")
  else()
    find_package(pybind11 2.6 CONFIG QUIET)
    if(NOT pybind11_FOUND)
      set(_replan_python_missing "pybind11-dev")
    else()
      execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _no_numpy
                      OUTPUT_QUIET ERROR_QUIET)
      if(NOT _no_numpy EQUAL 0)
        set(_replan_python_missing "python3-numpy (numpy for ${Python_EXECUTABLE})")
      endif()
    endif()
  endif()
  if(_replan_python_missing STREQUAL "")
    set(REPLAN_PYTHON_ENABLED ON)
  elseif(_replan_python_mode STREQUAL "AUTO")
    message(STATUS "${_replan_python_missing} not found: building without the Python module "
                   "(bash scripts/install-deps.sh installs it)")
  else()
    message(FATAL_ERROR "REPLAN_WITH_PYTHON=${REPLAN_WITH_PYTHON} but ${_replan_python_missing} was not "
                        "found: install it (bash scripts/install-deps.sh does), or configure with "
                        "-DREPLAN_WITH_PYTHON=OFF or AUTO")
  endif()
else()
  message(STATUS "REPLAN_WITH_PYTHON=${REPLAN_WITH_PYTHON}: building without the Python module")
endif()

if(REPLAN_PYTHON_ENABLED)
  if(REPLAN_SANITIZE)
    message(FATAL_ERROR "REPLAN_SANITIZE=ON cannot load the Python module into an uninstrumented "
                        "interpreter: configure with -DREPLAN_WITH_PYTHON=OFF (the asan preset does)")
  endif()
  set(_py_dir ${PROJECT_SOURCE_DIR}/python)
  set(_py_out ${PROJECT_BINARY_DIR}/python/replan)
  file(GLOB _py_binding_sources CONFIGURE_DEPENDS ${_py_dir}/bindings/*.cpp)
  pybind11_add_module(replan_python MODULE NO_EXTRAS ${_py_binding_sources})  # no LTO: the work is in the static libraries
  target_link_libraries(replan_python PRIVATE replan::replan replan_warnings)
  target_include_directories(replan_python PRIVATE ${_py_dir}/bindings)
  set_target_properties(replan_python PROPERTIES OUTPUT_NAME _replan LIBRARY_OUTPUT_DIRECTORY ${_py_out})
  target_compile_definitions(replan_python PRIVATE REPLAN_PYTHON_VERSION="${REPLAN_VERSION_STRING}")

  # The pure-Python part and the stubs beside the extension, so the build tree is importable;
  # the figure script travels inside the package (replan.report draws with it).
  file(GLOB _py_files CONFIGURE_DEPENDS ${_py_dir}/replan/*.py ${_py_dir}/replan/*.pyi ${_py_dir}/replan/py.typed)
  set(_py_copied)
  foreach(f IN LISTS _py_files)
    get_filename_component(_name ${f} NAME)
    add_custom_command(OUTPUT ${_py_out}/${_name} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${_py_out}/${_name}
                       DEPENDS ${f} VERBATIM)
    list(APPEND _py_copied ${_py_out}/${_name})
  endforeach()
  add_custom_command(OUTPUT ${_py_out}/figures_script.py
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/scripts/figures.py
                             ${_py_out}/figures_script.py
                     DEPENDS ${PROJECT_SOURCE_DIR}/scripts/figures.py VERBATIM)
  list(APPEND _py_copied ${_py_out}/figures_script.py)
  add_custom_target(replan_python_files ALL DEPENDS ${_py_copied})
  add_dependencies(replan_python replan_python_files)

  # Where the package installs under the prefix: the interpreter's own scheme with the prefix
  # as its base (Debian: lib/python3.X/dist-packages, on /usr/local's sys.path).
  if(NOT DEFINED REPLAN_PYTHON_INSTALL_DIR)
    execute_process(
      COMMAND ${Python_EXECUTABLE} -c
        "import sysconfig as s; n = s.get_default_scheme(); p = s.get_path('platlib', n, vars={'base': '/P', 'platbase': '/P'}); print(p.replace('/P/local/', '').replace('/P/', '', 1) if p.startswith('/P/') else s.get_path('platlib', 'posix_prefix', vars={'base': '/P', 'platbase': '/P'})[3:])"
      OUTPUT_VARIABLE _py_site OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(REPLAN_PYTHON_INSTALL_DIR ${_py_site} CACHE STRING "Python site directory, relative to the prefix")
  endif()
  install(TARGETS replan_python LIBRARY DESTINATION ${REPLAN_PYTHON_INSTALL_DIR}/replan)
  install(FILES ${_py_copied} DESTINATION ${REPLAN_PYTHON_INSTALL_DIR}/replan)
  message(STATUS "replan: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), installs into "
                 "<prefix>/${REPLAN_PYTHON_INSTALL_DIR}")
endif()
