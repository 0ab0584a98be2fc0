# The arm-trace viewer (viewer/): three.js and the viewer bundled by esbuild into one page that
# is compiled into the replan library (replan::viewer_html, `replan arm view`).
# REPLAN_WITH_VIEWER: AUTO (default) builds it when node and npm are found, ON requires them,
# OFF leaves it out. At build time: viewer/package.json and package-lock.json are copied into
# <build>/viewer, `npm ci` installs the pinned three and esbuild there (node_modules never lands
# in the source tree), viewer/build.cjs bundles viewer/src and writes the page as a generated C++
# source. Sets REPLAN_VIEWER_ENABLED. Included after the replan_viewer target is defined.
set(REPLAN_WITH_VIEWER AUTO CACHE STRING "The arm-trace viewer page (AUTO, ON or OFF; needs node and npm)")
set_property(CACHE REPLAN_WITH_VIEWER PROPERTY STRINGS AUTO ON OFF)
set(REPLAN_VIEWER_ENABLED OFF)
include(${CMAKE_CURRENT_LIST_DIR}/feature_mode.cmake)
replan_feature_mode(REPLAN_WITH_VIEWER _replan_viewer_mode)
if(NOT _replan_viewer_mode STREQUAL "OFF")
  find_program(REPLAN_NODE_EXECUTABLE node)
  find_program(REPLAN_NPM_EXECUTABLE npm)
  if(REPLAN_NODE_EXECUTABLE AND REPLAN_NPM_EXECUTABLE)
    set(REPLAN_VIEWER_ENABLED ON)
  elseif(_replan_viewer_mode STREQUAL "AUTO")
    message(STATUS "node or npm not found: building without the arm-trace viewer (install npm, "
                   "e.g. bash scripts/install-deps.sh, for `replan arm view`)")
  else()
    message(FATAL_ERROR "REPLAN_WITH_VIEWER=${REPLAN_WITH_VIEWER} but node and npm were not both "
                        "found (node: '${REPLAN_NODE_EXECUTABLE}', npm: '${REPLAN_NPM_EXECUTABLE}'): "
                        "install npm (bash scripts/install-deps.sh does), or configure with "
                        "-DREPLAN_WITH_VIEWER=OFF or AUTO")
  endif()
else()
  message(STATUS "REPLAN_WITH_VIEWER=${REPLAN_WITH_VIEWER}: building without the arm-trace viewer")
endif()

if(REPLAN_VIEWER_ENABLED)
  set(_viewer_src ${PROJECT_SOURCE_DIR}/viewer)
  set(_viewer_dir ${PROJECT_BINARY_DIR}/viewer)
  file(MAKE_DIRECTORY ${_viewer_dir})
  # --prefer-offline: npm's cache serves a rebuild without the network when it can.
  add_custom_command(
    OUTPUT ${_viewer_dir}/npm-ci.stamp
    COMMAND ${CMAKE_COMMAND} -E copy ${_viewer_src}/package.json ${_viewer_src}/package-lock.json
            ${_viewer_dir}
    COMMAND ${REPLAN_NPM_EXECUTABLE} ci --no-audit --no-fund --prefer-offline --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${_viewer_dir}/npm-ci.stamp
    DEPENDS ${_viewer_src}/package.json ${_viewer_src}/package-lock.json
    WORKING_DIRECTORY ${_viewer_dir}
    COMMENT "viewer: npm ci (three.js, esbuild) in ${_viewer_dir}"
    VERBATIM)
  file(GLOB _viewer_sources CONFIGURE_DEPENDS ${_viewer_src}/src/*)
  add_custom_command(
    OUTPUT ${_viewer_dir}/viewer_page_data.cpp ${_viewer_dir}/viewer.bundle.js
    COMMAND ${REPLAN_NODE_EXECUTABLE} ${_viewer_src}/build.cjs
            --node-modules ${_viewer_dir}/node_modules
            --out-js ${_viewer_dir}/viewer.bundle.js --out-cpp ${_viewer_dir}/viewer_page_data.cpp
    DEPENDS ${_viewer_dir}/npm-ci.stamp ${_viewer_src}/build.cjs ${_viewer_sources}
    WORKING_DIRECTORY ${_viewer_dir}
    COMMENT "viewer: bundling viewer/src with three.js into the page"
    VERBATIM)
  target_sources(replan_viewer PRIVATE ${_viewer_dir}/viewer_page_data.cpp)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/replan/viewer/viewer_page.cpp PROPERTIES
                              COMPILE_DEFINITIONS REPLAN_HAVE_VIEWER=1)
  message(STATUS "node and npm found: building the arm-trace viewer (replan arm view)")
endif()
