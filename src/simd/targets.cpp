// Target listing and forcing for the SIMD layer (targets.h), over Highway's own registry.
#include "simd/targets.h"

#include <hwy/highway.h>
#include <hwy/targets.h>

namespace candela::simd {

std::vector<Target> available_targets() {
  std::vector<Target> out;
  for (int64_t t : hwy::SupportedAndGeneratedTargets()) out.push_back({t, hwy::TargetName(t)});
  return out;
}

Target current_target() {
  const std::vector<Target> all = available_targets();
  return all.empty() ? Target{HWY_STATIC_TARGET, hwy::TargetName(HWY_STATIC_TARGET)} : all.front();
}

ScopedTarget::ScopedTarget(const Target& target) {
  hwy::SetSupportedTargetsForTest(target.bits);
}
ScopedTarget::~ScopedTarget() {
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace candela::simd
