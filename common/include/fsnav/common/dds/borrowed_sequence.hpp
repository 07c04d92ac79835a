#pragma once
// Sequences of a sample that borrow the caller's buffer instead of owning a copy (sample.hpp's
// helpers copy into dds_alloc'd memory). For large payloads sent as they are, e.g. the sim's
// frames: no copy, and no zeroing (dds_alloc zeroes what it allocates).
#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace fsnav::dds {

// Points a sequence at `count` elements that the caller owns, without copying them (and
// without dds_alloc, which zeroes what it allocates): the sample does not free them
// (_release false). dds_write serializes the sample before it returns, so the elements must
// stay alive and unchanged only while the sample may still be written; a sample kept for
// re-sending must be dropped before they change or go.
template <class Seq, class Elem>
void borrow_sequence(Seq& seq, const Elem* data, size_t count) {
  static_assert(std::is_same_v<std::remove_pointer_t<decltype(seq._buffer)>, Elem>);
  if (seq._release) dds_free(seq._buffer);
  seq._buffer = const_cast<Elem*>(data);
  seq._length = seq._maximum = static_cast<uint32_t>(count);
  seq._release = false;
}


}  // namespace fsnav::dds
