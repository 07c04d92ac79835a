# Each benchmark area is bench/<area>/CMakeLists.txt; executables are named bench_<name>.
file(GLOB area_lists CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${area_lists})
  get_filename_component(area ${list} DIRECTORY)
  add_subdirectory(${area})
endforeach()
