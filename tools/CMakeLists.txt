# One folder per tool.
file(GLOB tool_lists CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${tool_lists})
  get_filename_component(tool ${list} DIRECTORY)
  add_subdirectory(${tool})
endforeach()
