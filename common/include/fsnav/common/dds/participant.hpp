#pragma once
// A domain participant that carries its fsnav service name in its user data, so that
// peers (and fsnav-spy) can tell which process it is.
#include <string>

#include "fsnav/common/dds/entity.hpp"

namespace fsnav::dds {

class Participant {
 public:
  Participant(dds_domainid_t domain, std::string service_name);

  dds_entity_t handle() const { return entity_.handle(); }
  dds_domainid_t domain() const { return domain_; }
  const std::string& service_name() const { return service_name_; }

 private:
  dds_domainid_t domain_;
  std::string service_name_;
  Entity entity_;
};

// The user-data prefix that marks an fsnav participant: "fsnav:<service name>".
inline constexpr const char* kServiceUserDataPrefix = "fsnav:";

}  // namespace fsnav::dds
