#include "fsnav/spy/serialized_samples.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>

#include "fsnav/common/dds/entity.hpp"

namespace fsnav::spy {

namespace {

uint64_t now_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

std::string bytes_of(const ddsi_serdata* data) {
  std::string bytes(ddsi_serdata_size(data), '\0');
  ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
  return bytes;
}

dds_entity_t checked(dds_entity_t entity, const char* what) {
  if (entity < 0) throw std::runtime_error(std::string(what) + ": " + dds_strretcode(entity));
  return entity;
}

}  // namespace

std::vector<SerializedSample> take_serialized(dds_entity_t reader) {
  constexpr uint32_t kBatch = 32;
  std::vector<SerializedSample> out;
  for (;;) {
    ddsi_serdata* data[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_takecdr(reader, data, kBatch, infos, DDS_ANY_STATE);
    if (n <= 0) return out;
    const uint64_t received = now_ns();
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data)
        out.push_back({bytes_of(data[i]), static_cast<uint64_t>(infos[i].source_timestamp), received});
      ddsi_serdata_unref(data[i]);
    }
  }
}

TopicSertype::TopicSertype(dds_entity_t participant, dds_entity_t topic, const void* probe) {
  const std::string partition = "fsnav-spy.sertype." + std::to_string(::getpid());
  dds_qos_t* qos = dds_create_qos();
  dds_qset_partition1(qos, partition.c_str());
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds::Entity reader(dds_create_reader(participant, topic, qos, nullptr));
  dds::Entity writer(dds_create_writer(participant, topic, qos, nullptr));
  dds_delete_qos(qos);
  checked(reader.handle(), "sertype probe reader");
  checked(writer.handle(), "sertype probe writer");
  checked(dds_write(writer.handle(), probe), "sertype probe write");
  // Delivery to a reader of the same participant happens inside dds_write; the wait only
  // covers a configuration that would route it through the network.
  dds::Entity waitset(checked(dds_create_waitset(participant), "waitset"));
  dds::Entity condition(checked(dds_create_readcondition(reader.handle(), DDS_ANY_STATE), "readcondition"));
  dds_waitset_attach(waitset.handle(), condition.handle(), 0);
  ddsi_serdata* data = nullptr;
  dds_sample_info_t info;
  for (int attempt = 0; attempt < 20 && !type_; ++attempt) {
    if (dds_takecdr(reader.handle(), &data, 1, &info, DDS_ANY_STATE) == 1) {
      type_ = ddsi_sertype_ref(data->type);
      ddsi_serdata_unref(data);
    } else {
      dds_waitset_wait(waitset.handle(), nullptr, 0, DDS_MSECS(100));
    }
  }
  if (!type_) throw std::runtime_error("the sertype probe sample did not come back");
}

TopicSertype::~TopicSertype() {
  if (type_) ddsi_sertype_unref(const_cast<ddsi_sertype*>(type_));
}

bool write_serialized(dds_entity_t writer, const TopicSertype& type, std::string_view cdr) {
  ddsrt_iovec_t iov;
  iov.iov_base = const_cast<char*>(cdr.data());
  iov.iov_len = static_cast<ddsrt_iov_len_t>(cdr.size());
  ddsi_serdata* data = ddsi_serdata_from_ser_iov(type.get(), SDK_DATA, 1, &iov, cdr.size());
  if (!data) return false;  // from_ser checks the bytes against the type (normalisation)
  const dds_return_t rc = dds_writecdr(writer, data);  // takes over our reference
  if (rc < 0) throw std::runtime_error(std::string("dds_writecdr: ") + dds_strretcode(rc));
  return true;
}

}  // namespace fsnav::spy
