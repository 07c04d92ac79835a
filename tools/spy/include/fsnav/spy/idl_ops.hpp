#pragma once
// What the IDL says about one field that its C type does not: a bounded sequence's bound
// and an enum's highest value. Both live only in the serializer program idlc generates for
// each type (the topic descriptor's ops, see dds/ddsc/dds_opcodes.h); this reads them from
// there, so the JSON reader checks the same limits Cyclone would on write.
#include <cstddef>
#include <cstdint>
#include <optional>

namespace fsnav::spy {

struct FieldOps {
  uint32_t type = 0;             // DDS_OP_VAL_* of the field
  uint32_t element_type = 0;     // DDS_OP_VAL_* of a sequence's elements
  uint32_t sequence_bound = 0;   // 0: unbounded (or not a sequence)
  uint32_t enum_max = 0;         // an enum field's, or an enum sequence's elements' highest value
  const uint32_t* struct_ops = nullptr;  // a nested struct's fields, or a struct sequence's elements'
};

// The field at byte `offset` of the struct whose ops start at `ops`; nullopt when no field
// starts there. Throws std::logic_error on op codes fsnav's IDL does not use (unions,
// arrays, optional or mutable members): the reader would otherwise misread them.
std::optional<FieldOps> field_at(const uint32_t* ops, size_t offset);
// How many fields the struct whose ops start at `ops` has.
size_t field_count(const uint32_t* ops);

}  // namespace fsnav::spy
