# The layer check of core (doc/architecture.md): includes point downwards only,
#   common -> geometry, waves, scene -> system -> hydro, forces, control -> dynamics -> case
#   -> build, devices -> view, analysis
# (scene: the render-neutral scene data the models draw into; devices: each device type is a
# component that parses its case entry, builds its model and draws itself,
# case/components.h, so it sits above the case; view: the scene of a run)
# (one level may include its own level and any below). Every #include "seaway/<folder>/..." or
# "../<folder>/..." in core/include/seaway/<folder>/ and core/src/<folder>/ is checked against
# it; a file at the top of core/include/seaway/ (error.h, units.h, ...) is common.
#
# No include runs upwards (the last known pairs went with the system/build split); KNOWN
# stays for a pair that must be tolerated for a while: a listed pair that no longer occurs
# fails too, so the list only shrinks.
#
#   cmake -DSOURCE=<repository> -P tests/layers/check_layers.cmake
#   ... -DPLANT=<file> -DPLANT_LAYER=<folder>   also checks <file> as if it were in <folder>
#                                              (the test that shows the check failing)

if(NOT SOURCE)
  message(FATAL_ERROR "usage: cmake -DSOURCE=<repository> -P check_layers.cmake")
endif()

set(levels common geometry:1 waves:1 scene:1 system:2 hydro:3 forces:3 control:3
    dynamics:4 case:5 build:6 devices:6 view:7 analysis:7)
set(common_level 0)
foreach(entry ${levels})
  if(entry MATCHES "^([a-z_]+):([0-9]+)$")
    set(${CMAKE_MATCH_1}_level ${CMAKE_MATCH_2})
  endif()
endforeach()

# folder>included: tolerated upward includes (none).
set(KNOWN "")

file(GLOB_RECURSE files RELATIVE ${SOURCE}
     ${SOURCE}/core/include/seaway/*.h ${SOURCE}/core/src/*.h ${SOURCE}/core/src/*.cpp)
set(checked "")
foreach(f ${files})
  if(f MATCHES "^core/include/seaway/([a-z_]+)/")
    set(layer ${CMAKE_MATCH_1})
  elseif(f MATCHES "^core/include/seaway/[^/]+$")
    set(layer common)
  elseif(f MATCHES "^core/src/([a-z_]+)/")
    set(layer ${CMAKE_MATCH_1})
  else()
    continue()
  endif()
  list(APPEND checked "${SOURCE}/${f}|${layer}")
endforeach()
if(PLANT)
  list(APPEND checked "${PLANT}|${PLANT_LAYER}")
endif()

set(failures 0)
set(seen "")
foreach(item ${checked})
  string(REPLACE "|" ";" pair "${item}")
  list(GET pair 0 path)
  list(GET pair 1 layer)
  if(NOT DEFINED ${layer}_level)
    message(SEND_ERROR "${path}: folder '${layer}' is not in the layer list (tests/layers)")
    math(EXPR failures "${failures} + 1")
    continue()
  endif()
  file(STRINGS ${path} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line ${lines})
    if(line MATCHES "\"seaway/([a-z_]+)/")
      set(target ${CMAKE_MATCH_1})
    elseif(line MATCHES "\"\\.\\./([a-z_]+)/")
      set(target ${CMAKE_MATCH_1})
    else()
      continue()
    endif()
    if(NOT DEFINED ${target}_level)
      continue()
    endif()
    if(${target}_level GREATER ${layer}_level)
      list(APPEND seen "${layer}>${target}")
      list(FIND KNOWN "${layer}>${target}" known)
      if(known EQUAL -1)
        message(SEND_ERROR "${path}: ${layer} (level ${${layer}_level}) includes ${target} "
                           "(level ${${target}_level}), an upward include: ${line}")
        math(EXPR failures "${failures} + 1")
      endif()
    endif()
  endforeach()
endforeach()
foreach(k ${KNOWN})
  list(FIND seen "${k}" found)
  if(found EQUAL -1)
    message(SEND_ERROR "the known upward include ${k} no longer occurs: take it off KNOWN in "
                       "tests/layers/check_layers.cmake")
    math(EXPR failures "${failures} + 1")
  endif()
endforeach()
list(LENGTH checked n)
if(failures GREATER 0)
  message(FATAL_ERROR "layer check: ${failures} problem(s) in ${n} files")
endif()
message(STATUS "layer check: ${n} files, no new upward include (${KNOWN})")
