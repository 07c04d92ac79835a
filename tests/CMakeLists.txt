include(GoogleTest)

# Test support: the helpers under tests/support/ and the fixtures one area's tests share with
# another's or with a bench (sim/sim_fixtures.hpp, reactive/synthetic_world.hpp, ...), included
# from the tests/ root as "support/temp_dir.hpp", never by a relative path.
add_library(fsnav_test_support INTERFACE)
target_include_directories(fsnav_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# fsnav_test(<area> <unit> [LIBS ...] [LABELS ...] [NO_AREA_LABEL] [TIMEOUT S]):
# tests/<area>/test_<unit>.cpp as executable test_<area>_<unit>, registered per test case
# with CTest, labelled <area> (unless NO_AREA_LABEL) and LABELS; TIMEOUT overrides ctest's.
function(fsnav_test area unit)
  cmake_parse_arguments(ARG "NO_AREA_LABEL" "TIMEOUT" "LIBS;LABELS" ${ARGN})
  set(target test_${area}_${unit})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${area}/test_${unit}.cpp)
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} fsnav_test_support fsnav_common GTest::gtest GTest::gtest_main fsnav_warnings)
  target_compile_definitions(${target} PRIVATE
    FSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FSNAV_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  gtest_discover_tests(${target}
    PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/config/cyclonedds.xml"
    DISCOVERY_TIMEOUT 30)
  set(labels ${ARG_LABELS})
  if(NOT ARG_NO_AREA_LABEL)
    list(PREPEND labels ${area})
  endif()
  fsnav_label_discovered_tests(${target} "${ARG_TIMEOUT}" ${labels})
endfunction()

# Labels go on the discovered tests from an include file CTest reads after the one
# gtest_discover_tests wrote: through its PROPERTIES a list value loses its escaping
# on the way to the discovery script, so a second label was read as a property name
# (`ctest -L multiprocess` found nothing).
function(fsnav_label_discovered_tests target timeout)
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  set(timeout_property "")
  if(timeout)
    set(timeout_property " TIMEOUT ${timeout}")
  endif()
  file(WRITE ${labels_file}
    "if(DEFINED ${target}_TESTS)\n"
    "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${ARGN}\"${timeout_property})\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

file(GLOB area_lists CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${area_lists})
  get_filename_component(area ${list} DIRECTORY)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${list})
endforeach()
