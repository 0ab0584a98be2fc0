# replan_feature_mode(OPTION OUT): the value of an AUTO/ON/OFF cache option (REPLAN_WITH_OMPL,
# REPLAN_WITH_VIEWER) as AUTO, ON or OFF in OUT; CMake's other spellings of true and false are
# accepted, anything else stops the configure naming the option.
function(replan_feature_mode option out)
  string(TOUPPER "${${option}}" mode)
  if(mode MATCHES "^(ON|TRUE|YES|1)$")
    set(mode ON)
  elseif(mode MATCHES "^(OFF|FALSE|NO|0)$")
    set(mode OFF)
  elseif(NOT mode STREQUAL "AUTO")
    message(FATAL_ERROR "${option}='${${option}}': must be AUTO, ON or OFF")
  endif()
  set(${out} ${mode} PARENT_SCOPE)
endfunction()
