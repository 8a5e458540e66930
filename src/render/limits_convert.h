// The public load limits (candela/limits.h) as core/limits.h's Limits (limits.cpp).
#pragma once
#include <candela/limits.h>

#include "core/limits.h"

namespace candela::api {

Limits to_internal(const LoadLimits& limits);

}  // namespace candela::api
