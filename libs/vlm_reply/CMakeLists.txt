# fsnav_vlm_reply: model text → one JSON object, and the JSON each typed task must return.
# Shared by the proxy (it checks every reply) and its clients (the schemas they send).
# The skills' reply schemas are written once, in skills/<name>.md; this header is made from them
# at build time (the deliberator's built-in skills and the proxy's defaults include it).
set(skill_schemas_header ${CMAKE_CURRENT_BINARY_DIR}/include/fsnav/vlm_reply/skill_schemas.hpp)
set(skill_schemas
  distant_frontier=kFrontierChoiceSchema recovery=kEscapeHeadingSchema
  rescan=kRescanSchema floor_change=kFloorChangeSchema)
set(skill_files ${skill_schemas})
list(TRANSFORM skill_files REPLACE "=.*" ".md")
list(TRANSFORM skill_files PREPEND ${PROJECT_SOURCE_DIR}/skills/)
add_custom_command(OUTPUT ${skill_schemas_header}
  COMMAND ${CMAKE_COMMAND} -DSKILLS_DIR=${PROJECT_SOURCE_DIR}/skills "-DSKILLS=${skill_schemas}"
          -DOUT=${skill_schemas_header} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_skill_schemas.cmake
  DEPENDS ${skill_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_skill_schemas.cmake
  COMMENT "Reply schemas from skills/*.md"
  VERBATIM)
add_custom_target(fsnav_skill_schemas DEPENDS ${skill_schemas_header})

add_library(fsnav_vlm_reply STATIC src/parser.cpp src/schemas.cpp src/schema_check.cpp ${skill_schemas_header})
add_dependencies(fsnav_vlm_reply fsnav_skill_schemas)
target_include_directories(fsnav_vlm_reply PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(fsnav_vlm_reply
  PUBLIC fsnav_common fsnav_vlm_proto nlohmann_json::nlohmann_json PRIVATE fsnav_warnings)

# The reply parser's fuzz target: libFuzzer under clang, a corpus replay driver otherwise.
# It compiles the parser itself, with its own sanitizer flags, so it links no fsnav library; the
# parser's one fsnav header (fsnav/common/expected.hpp) comes from fsnav_common's include root.
add_executable(fuzz_vlm_reply_parser src/fuzz_parser.cpp src/parser.cpp)
target_include_directories(fuzz_vlm_reply_parser
  PRIVATE include $<TARGET_PROPERTY:fsnav_common,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(fuzz_vlm_reply_parser PRIVATE nlohmann_json::nlohmann_json fsnav_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(fuzz_vlm_reply_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_vlm_reply_parser PRIVATE -fsanitize=fuzzer,address,undefined)
else()
  target_compile_definitions(fuzz_vlm_reply_parser PRIVATE FSNAV_FUZZ_REPLAY_DRIVER)
endif()
