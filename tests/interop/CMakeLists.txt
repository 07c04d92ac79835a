# Another DDS vendor reads fsnav's contract (label interop; DDS domain 228): eProsima's
# fastddsgen must accept idl/fsnav.idl as shipped, and a Fast DDS 2.9 reader built from its
# output decodes a live stack. Both need the Debian packages fastddsgen and libfastrtps-dev
# (scripts/setup installs them); without them the tests build but skip, saying which is missing.
find_program(FASTDDSGEN_PROGRAM fastddsgen)
find_package(fastcdr QUIET)
find_package(fastrtps QUIET)
set(interop_missing "")
if(NOT FASTDDSGEN_PROGRAM)
  list(APPEND interop_missing fastddsgen)
endif()
if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND)
  list(APPEND interop_missing libfastrtps-dev)
endif()
list(JOIN interop_missing " and " interop_missing_text)
if(interop_missing)
  message(STATUS "interop tests will skip: ${interop_missing_text} not found (scripts/setup installs them)")
endif()

set(fastddsgen_path "")
if(FASTDDSGEN_PROGRAM)
  set(fastddsgen_path ${FASTDDSGEN_PROGRAM})
endif()
fsnav_test(interop fastddsgen)
target_compile_definitions(test_interop_fastddsgen PRIVATE FSNAV_FASTDDSGEN="${fastddsgen_path}")

set(fastdds_reader "")
if(NOT interop_missing)
  # fastddsgen's C++ for the IDL, in the build tree only; it gets no warnings (generated code).
  set(fastdds_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/interop/fastddsgen)
  set(fastdds_gen_sources ${fastdds_gen_dir}/fsnav.cxx ${fastdds_gen_dir}/fsnavPubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${fastdds_gen_sources} ${fastdds_gen_dir}/fsnav.h ${fastdds_gen_dir}/fsnavPubSubTypes.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${fastdds_gen_dir}
    COMMAND ${FASTDDSGEN_PROGRAM} -replace -d ${fastdds_gen_dir} ${PROJECT_SOURCE_DIR}/idl/fsnav.idl
    DEPENDS ${PROJECT_SOURCE_DIR}/idl/fsnav.idl
    COMMENT "fastddsgen idl/fsnav.idl")
  add_library(fsnav_test_fastdds_types STATIC ${fastdds_gen_sources})
  target_include_directories(fsnav_test_fastdds_types SYSTEM PUBLIC ${fastdds_gen_dir})
  target_link_libraries(fsnav_test_fastdds_types PUBLIC fastrtps fastcdr)

  add_executable(fsnav_test_fastdds_reader ${CMAKE_CURRENT_LIST_DIR}/fastdds_reader.cpp)
  target_link_libraries(fsnav_test_fastdds_reader PRIVATE fsnav_test_fastdds_types nlohmann_json::nlohmann_json
                        fsnav_warnings)
  set(fastdds_reader ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fsnav_test_fastdds_reader)
endif()

# The real stack under fsnav-launch, fsnav-eval --attach, fsnav-spy list, and the Fast DDS reader.
fsnav_test(interop fastdds_reader LIBS fsnav_eval fsnav_sim_bridge nlohmann_json::nlohmann_json LABELS multiprocess)
target_compile_definitions(test_interop_fastdds_reader PRIVATE
  FSNAV_FASTDDS_READER="${fastdds_reader}" FSNAV_INTEROP_MISSING="${interop_missing_text}")
add_dependencies(test_interop_fastdds_reader fsnav-launch fsnav-eval fsnav-spy sim_bridge reactive_base memory_store
                 verification_gate deliberator vlm_proxy)
if(TARGET fsnav_test_fastdds_reader)
  add_dependencies(test_interop_fastdds_reader fsnav_test_fastdds_reader)
endif()
