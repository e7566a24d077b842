// The loader's limits as the lampa CLI sets them: the defaults of LoadLimits, raised (or lowered) by
// LAMPA_MAX_* environment variables (docs/loader.md, "Limits").
#pragma once

#include "core/gltf_loader.h"

namespace lampa::cli {

// The one place the environment is read for the loader: every row of loadLimitTable() whose variable is
// set replaces that default. A value that is not a whole number in [1, ceiling] is a UsageError (exit 2).
LoadLimits loadLimitsFromEnvironment();

}  // namespace lampa::cli
