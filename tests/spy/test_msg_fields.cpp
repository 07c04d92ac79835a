// common/msg_fields.hpp is written by hand beside idl/fsnav.idl. This walks the serializer
// program idlc generated for every topic type (its descriptor's ops, the IDL as Cyclone
// sees it) beside msg_fields.hpp's visit() of the same type, nested structs and sequences'
// elements included, and fails naming the type and field where they disagree: a field the
// IDL has and the list lacks, a field out of the IDL's order, or one of another size or kind.
#include <gtest/gtest.h>

#include <dds/ddsc/dds_opcodes.h>

#include <string>
#include <type_traits>
#include <vector>

#include "fsnav/common/msg_fields.hpp"
#include "fsnav/spy/idl_ops.hpp"

namespace {

using fsnav::msg::is_sequence;

template <class T>
constexpr bool is_struct = std::is_class_v<T> && !is_sequence<T>::value;

// The DDS_OP_VAL_* the IDL gives a field of C type T; 0 for a struct or sequence (checked
// by walking into it).
template <class T>
uint32_t value_kind() {
  if constexpr (std::is_same_v<T, bool>) return DDS_OP_VAL_BLN;
  else if constexpr (std::is_enum_v<T>) return DDS_OP_VAL_ENU;
  else if constexpr (std::is_arithmetic_v<T>)
    return sizeof(T) == 1 ? DDS_OP_VAL_1BY : sizeof(T) == 2 ? DDS_OP_VAL_2BY : sizeof(T) == 4 ? DDS_OP_VAL_4BY : DDS_OP_VAL_8BY;
  else if constexpr (std::is_array_v<T>) return DDS_OP_VAL_BST;
  else if constexpr (std::is_same_v<T, char*>) return DDS_OP_VAL_STR;
  else return 0;
}

class OpsWalk {
 public:
  OpsWalk(const void* base, const uint32_t* ops, std::string path, std::vector<std::string>& problems)
      : base_(static_cast<const char*>(base)), ops_(ops), path_(std::move(path)), problems_(problems) {}

  template <class T>
  static void check(T& sample, const uint32_t* ops, const std::string& path, std::vector<std::string>& problems) {
    OpsWalk walk(&sample, ops, path, problems);
    visit(sample, sample, walk);
    const size_t idl_fields = fsnav::spy::field_count(ops);
    if (walk.fields_ != idl_fields)
      problems.push_back(path + ": msg_fields.hpp lists " + std::to_string(walk.fields_) + " fields, the IDL has " +
                         std::to_string(idl_fields));
  }

  template <class T>
  void operator()(T& field, T&, const char* name) {
    const std::string path = path_ + "." + name;
    ++fields_;
    const auto offset = static_cast<size_t>(reinterpret_cast<const char*>(&field) - base_);
    if (fields_ > 1 && offset <= last_offset_) problems_.push_back(path + ": listed out of the IDL's order");
    last_offset_ = offset;
    const auto ops = fsnav::spy::field_at(ops_, offset);
    if (!ops) {
      problems_.push_back(path + ": the IDL has no field at its place");
      return;
    }
    if constexpr (is_sequence<T>::value) {
      using Element = std::remove_pointer_t<decltype(field._buffer)>;
      if (ops->type != DDS_OP_VAL_SEQ && ops->type != DDS_OP_VAL_BSQ) {
        problems_.push_back(path + ": a sequence in C, not in the IDL");
      } else if constexpr (is_struct<Element>) {
        Element element{};
        check(element, ops->struct_ops, path + "[]", problems_);
      } else if (ops->element_type != value_kind<Element>()) {
        problems_.push_back(path + "[]: element kind " + std::to_string(value_kind<Element>()) + " in C, " +
                            std::to_string(ops->element_type) + " in the IDL");
      }
    } else if constexpr (is_struct<T>) {
      if (ops->type != DDS_OP_VAL_STU && ops->type != DDS_OP_VAL_EXT) problems_.push_back(path + ": a struct in C only");
      else check(field, ops->struct_ops, path, problems_);
    } else if (ops->type != value_kind<T>()) {
      problems_.push_back(path + ": kind " + std::to_string(value_kind<T>()) + " in C, " + std::to_string(ops->type) +
                          " in the IDL");
    }
  }

 private:
  const char* base_;
  const uint32_t* ops_;
  std::string path_;
  std::vector<std::string>& problems_;
  size_t fields_ = 0;
  size_t last_offset_ = 0;
};

template <class T>
void check_topic(const fsnav::dds::TopicSpec<T>& topic, std::vector<std::string>& problems) {
  T sample{};
  OpsWalk::check(sample, fsnav::dds::TypeDescriptor<T>::get()->m_ops, topic.name, problems);
}

}  // namespace

TEST(MsgFields, EveryTopicTypeListsTheIdlsFieldsInOrder) {
  std::vector<std::string> problems;
  int topics = 0;
#define FSNAV_CHECK_TOPIC(spec) check_topic(fsnav::topics::spec, problems), ++topics;
  FSNAV_FOR_EACH_TOPIC(FSNAV_CHECK_TOPIC)
#undef FSNAV_CHECK_TOPIC
  EXPECT_EQ(topics, 19);
  std::string listed;
  for (const auto& p : problems) listed += "  " + p + "\n";
  EXPECT_TRUE(problems.empty()) << "common/msg_fields.hpp disagrees with idl/fsnav.idl:\n" << listed;
}
