#pragma once
// The two ways an external agent fails a run (docs/agent-protocol.md, "Errors"): it breaks the
// protocol (a bad line, a bad value, a wrong version, a timeout: exit 2, like any bad input) or it
// crashes (it cannot start, exits or is killed before the suite is done with it: exit 1). Both
// are one line naming the seed, the step and the agent's stderr log.
#include "core/error.hpp"

namespace twofacets::agent {

class ProtocolError : public InputError {
 public:
  using InputError::InputError;
};

class AgentCrashed : public ResourceError {
 public:
  explicit AgentCrashed(const std::string& what) : ResourceError(detail::oneLineMessage(what)) {}
};

}  // namespace twofacets::agent
