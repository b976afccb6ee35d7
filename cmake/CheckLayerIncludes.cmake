# cmake -DSOURCE_DIR=<repository> -P CheckLayerIncludes.cmake: fails, naming the file, the line and
# the two layers, on every #include "LAYER/..." that cmake/Layers.cmake does not let the including
# file's layer use. Run as the ctest test layers_include_check.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/Layers.cmake)
set(violations "")
foreach(layer IN LISTS RIGIDCAL_LAYERS)
  file(GLOB_RECURSE sources LIST_DIRECTORIES false "${SOURCE_DIR}/${layer}/*.h" "${SOURCE_DIR}/${layer}/*.cc")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" includes REGEX "^#include \"[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" used "${line}")
      if(used IN_LIST RIGIDCAL_LAYERS AND NOT used STREQUAL layer AND
         NOT used IN_LIST RIGIDCAL_LAYER_USES_${layer})
        file(RELATIVE_PATH relative "${SOURCE_DIR}" "${source}")
        string(APPEND violations "  ${relative}: ${line} (layer ${layer} may not use ${used})\n")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "Includes against the layer order of cmake/Layers.cmake:\n${violations}")
endif()
message(STATUS "Every #include keeps the layer order of cmake/Layers.cmake")
