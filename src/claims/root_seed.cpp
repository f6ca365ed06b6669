#include "claims/root_seed.hpp"

#include "config/settings.hpp"

namespace twofacets::claims {

std::uint64_t readRootSeed(const std::string& specDir) {
  const Settings run = Settings::fromFile(specDir + "/run.toml");
  const long long root = run.integer("run.root_seed");
  if (root < 0) run.reject("run.root_seed", "must be >= 0");
  return static_cast<std::uint64_t>(root);
}

}  // namespace twofacets::claims
