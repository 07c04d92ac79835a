#include "fsnav/common/dds/request_reply.hpp"

namespace fsnav::dds {

const char* to_string(RequestError error) {
  switch (error) {
    case RequestError::Timeout: return "timeout";
    case RequestError::ReplierLost: return "replier lost";
    case RequestError::NoReplier: return "no replier";
  }
  return "unknown";
}

}  // namespace fsnav::dds
