#pragma once
// Builds a backend by name from its settings. Throws ConfigError (or std::runtime_error
// for an unreadable replay log) naming what is wrong; the running backend stays as is.
#include <memory>
#include <string>

#include "fsnav/common/config.hpp"
#include "fsnav/vlm_proxy/backend.hpp"
#include "fsnav/vlm_proxy/oracle.hpp"

namespace fsnav::vlm_proxy {

struct BackendDeps {
  std::shared_ptr<Oracle> oracle;  // for `sim`
  std::string base_dir;            // where relative paths in backend settings start
};

std::shared_ptr<Backend> make_backend(const std::string& name, const Config& settings, const BackendDeps& deps);

}  // namespace fsnav::vlm_proxy
