# Debian splits OpenCV into per-module -dev packages; only libopencv-dev (which pulls
# every module) ships OpenCVConfig.cmake. This finds the modules fsnav installs and
# exposes them as imported targets OpenCV::<module>.
find_path(OpenCVParts_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module IN LISTS OpenCVParts_FIND_COMPONENTS)
  find_library(OpenCVParts_${module}_LIBRARY opencv_${module} REQUIRED)
  if(NOT TARGET OpenCV::${module})
    add_library(OpenCV::${module} UNKNOWN IMPORTED)
    set_target_properties(OpenCV::${module} PROPERTIES
      IMPORTED_LOCATION ${OpenCVParts_${module}_LIBRARY}
      INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${OpenCVParts_INCLUDE_DIR}
      INTERFACE_INCLUDE_DIRECTORIES ${OpenCVParts_INCLUDE_DIR})
  endif()
endforeach()
set(OpenCVParts_FOUND TRUE)
