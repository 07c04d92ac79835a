#include "fsnav/spy/idl_ops.hpp"

#include <dds/dds.h>
#include <dds/ddsc/dds_opcodes.h>

#include <stdexcept>
#include <string>

namespace fsnav::spy {

namespace {

[[noreturn]] void unsupported(uint32_t op) {
  throw std::logic_error("fsnav-spy: unsupported IDL op 0x" + std::to_string(op) +
                         " (unions, arrays, optional and mutable members are not read)");
}

// Words after [op][offset] that describe a sequence's elements (element insn excluded).
uint32_t element_words(uint32_t element_type) {
  switch (element_type) {
    case DDS_OP_VAL_1BY: case DDS_OP_VAL_2BY: case DDS_OP_VAL_4BY: case DDS_OP_VAL_8BY:
    case DDS_OP_VAL_BLN: case DDS_OP_VAL_STR:
      return 0;
    case DDS_OP_VAL_BST: case DDS_OP_VAL_ENU:
      return 1;  // max-size or max
    case DDS_OP_VAL_STU: case DDS_OP_VAL_SEQ: case DDS_OP_VAL_BSQ:
      return 2;  // elem-size, [next-insn, elem-insn]
    default:
      return 0xffffffffu;
  }
}

// Decodes the field instruction at `op` and returns how many words it takes.
uint32_t decode(const uint32_t* op, FieldOps& out) {
  const uint32_t word = op[0];
  if (DDS_OP_FLAGS(word) & (DDS_OP_FLAG_OPT | DDS_OP_FLAG_BASE) || (word & DDS_OP_FLAG_EXT)) unsupported(word);
  out = FieldOps{};
  out.type = DDS_OP_TYPE(word);
  switch (out.type) {
    case DDS_OP_VAL_1BY: case DDS_OP_VAL_2BY: case DDS_OP_VAL_4BY: case DDS_OP_VAL_8BY:
    case DDS_OP_VAL_BLN: case DDS_OP_VAL_STR:
      return 2;
    case DDS_OP_VAL_BST:
      return 3;
    case DDS_OP_VAL_ENU:
      out.enum_max = op[2];
      return 3;
    case DDS_OP_VAL_EXT:
      out.struct_ops = op + DDS_OP_ADR_JSR(op[2]);
      return 3;
    case DDS_OP_VAL_SEQ: case DDS_OP_VAL_BSQ: {
      out.element_type = DDS_OP_SUBTYPE(word);
      const bool bounded = out.type == DDS_OP_VAL_BSQ;
      const uint32_t* args = op + 2 + (bounded ? 1 : 0);
      if (bounded) out.sequence_bound = op[2];
      const uint32_t extra = element_words(out.element_type);
      if (extra == 0xffffffffu) unsupported(word);
      if (out.element_type == DDS_OP_VAL_ENU) out.enum_max = args[0];
      if (extra == 2) out.struct_ops = op + DDS_OP_ADR_JSR(args[1]);
      return 2 + (bounded ? 1 : 0) + extra;
    }
    default:
      unsupported(word);
  }
}

// Calls `each(op, field)` for every field of the struct at `ops` until it returns true.
template <class F>
void for_each_field(const uint32_t* ops, F each) {
  const uint32_t* op = ops;
  if (DDS_OP(*op) == DDS_OP_DLC) ++op;  // appendable struct: a header, then the same fields
  while (DDS_OP(*op) != DDS_OP_RTS) {
    if (DDS_OP(*op) != DDS_OP_ADR) unsupported(*op);
    FieldOps field;
    const uint32_t words = decode(op, field);
    if (each(op, field)) return;
    op += words;
  }
}

}  // namespace

std::optional<FieldOps> field_at(const uint32_t* ops, size_t offset) {
  std::optional<FieldOps> found;
  for_each_field(ops, [&](const uint32_t* op, const FieldOps& field) {
    if (op[1] == offset) found = field;
    return found.has_value();
  });
  return found;
}

size_t field_count(const uint32_t* ops) {
  size_t count = 0;
  for_each_field(ops, [&](const uint32_t*, const FieldOps&) {
    ++count;
    return false;
  });
  return count;
}

}  // namespace fsnav::spy
