include(GoogleTest)

# fsnav_test(<area> <unit> [LIBS ...] [LABELS ...]): tests/<area>/test_<unit>.cpp as
# executable test_<area>_<unit>, registered per test case with CTest.
function(fsnav_test area unit)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  set(target test_${area}_${unit})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${area}/test_${unit}.cpp)
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} fsnav_common GTest::gtest GTest::gtest_main fsnav_warnings)
  target_compile_definitions(${target} PRIVATE
    FSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FSNAV_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  # gtest_discover_tests re-splits PROPERTIES on ';': a list value must keep its
  # separators escaped or its second item is read as a property name.
  set(labels ${area} ${ARG_LABELS})
  string(REPLACE ";" "\\;" labels "${labels}")
  gtest_discover_tests(${target}
    PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/config/cyclonedds.xml"
               LABELS "${labels}"
    DISCOVERY_TIMEOUT 30)
endfunction()

file(GLOB area_lists CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${area_lists})
  get_filename_component(area ${list} DIRECTORY)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${list})
endforeach()
