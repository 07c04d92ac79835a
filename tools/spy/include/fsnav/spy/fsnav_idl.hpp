#pragma once
// The fsnav IDL as recordings and the Foxglove bridge publish it: MCAP's and Foxglove's
// `omgidl` schema encoding takes a self-contained IDL file and the type's scoped name
// (fsnav::msg::Observation), which is exactly what idl/fsnav.idl and the DDS type names are.
#include <string>
#include <string_view>

namespace fsnav::spy {

inline constexpr std::string_view kSchemaEncoding = "omgidl";
inline constexpr std::string_view kMessageEncoding = "cdr";

// The text of idl/fsnav.idl the binary was built from (generated, embed_idl.cmake).
std::string_view fsnav_idl();

// True when `type` ("fsnav::msg::Clock") names a struct that fsnav_idl() defines.
bool idl_defines_struct(std::string_view type);

}  // namespace fsnav::spy
