# cmake -DIDL=<fsnav.idl> -DOUT=<file.cpp> -P embed_idl.cmake
# Writes the IDL text as a C++ string, so that recordings and the bridge carry the schema the
# binary was built from (a raw string literal: the IDL has no ")fsnav_idl\"" in it).
file(READ ${IDL} text)
file(WRITE ${OUT}.tmp
  "// Generated from idl/fsnav.idl by tools/spy/embed_idl.cmake; do not edit.\n"
  "#include \"fsnav/spy/fsnav_idl.hpp\"\n"
  "namespace fsnav::spy {\n"
  "std::string_view fsnav_idl() {\n"
  "  static constexpr char text[] = R\"fsnav_idl(${text})fsnav_idl\";\n"
  "  return {text, sizeof text - 1};\n"
  "}\n"
  "}  // namespace fsnav::spy\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
