# The optional OMPL bridge. REPLAN_WITH_OMPL: AUTO (default) builds it when Debian's
# libompl-dev is installed, ON requires it, OFF leaves it out. Sets REPLAN_OMPL_ENABLED, and
# when enabled the interface target replan_ompl_deps (OMPL's headers as SYSTEM, so they are
# held to no warning flags of ours) and REPLAN_OMPL_LIBRARY (libompl.so).
set(REPLAN_OMPL_ENABLED OFF)
include(${CMAKE_CURRENT_LIST_DIR}/feature_mode.cmake)
replan_feature_mode(REPLAN_WITH_OMPL _replan_ompl_mode)
if(NOT _replan_ompl_mode STREQUAL "OFF")
  find_package(ompl QUIET PATHS /usr/share/ompl/cmake)
  if(OMPL_FOUND AND OMPL_VERSION VERSION_GREATER_EQUAL 1.5 AND OMPL_INCLUDE_DIR)
    set(REPLAN_OMPL_ENABLED ON)
  elseif(_replan_ompl_mode STREQUAL "AUTO")
    message(STATUS "OMPL not found: building without the OMPL bridge (install libompl-dev, "
                   "e.g. bash scripts/install-deps.sh, to add the ompl:* planners)")
  else()
    message(FATAL_ERROR "REPLAN_WITH_OMPL=${REPLAN_WITH_OMPL} but OMPL (>= 1.5) was not found: "
                        "install Debian's libompl-dev (bash scripts/install-deps.sh does), or "
                        "configure with -DREPLAN_WITH_OMPL=OFF or AUTO")
  endif()
endif()
if(REPLAN_OMPL_ENABLED)
  list(GET OMPL_LIBRARIES 0 REPLAN_OMPL_LIBRARY)  # libompl.so; the rest are its own deps
  add_library(replan_ompl_deps INTERFACE)
  # Only OMPL's own include directory (and Eigen's): its config also lists /usr/include,
  # which as a SYSTEM directory would reorder the compiler's standard headers.
  target_include_directories(replan_ompl_deps SYSTEM INTERFACE ${OMPL_INCLUDE_DIR} /usr/include/eigen3)
  message(STATUS "OMPL ${OMPL_VERSION} found: building the OMPL bridge (ompl:* planners)")
endif()
