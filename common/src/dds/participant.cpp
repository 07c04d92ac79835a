#include "fsnav/common/dds/participant.hpp"

#include "fsnav/common/dds/sample.hpp"

namespace fsnav::dds {

Participant::Participant(dds_domainid_t domain, std::string service_name)
    : domain_(domain), service_name_(std::move(service_name)) {
  dds_qos_t* qos = dds_create_qos();
  const std::string user_data = kServiceUserDataPrefix + service_name_;
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  dds_qset_entity_name(qos, service_name_.c_str());
  const dds_entity_t handle = dds_create_participant(domain_, qos, nullptr);
  dds_delete_qos(qos);
  entity_ = Entity(check(handle, "dds_create_participant"));
}

}  // namespace fsnav::dds
