// The limits as the lampa CLI sets them: the defaults of LoadLimits, CliLimits, the trace importer's
// ImportLimits and export-gl's ExportLimits, raised (or lowered) by LAMPA_MAX_* environment variables
// (docs/loader.md and docs/reliability.md, "Limits"). The only place the environment is read for limits.
#pragma once

#include "gltf/gltf_loader.h"
#include "export_gl/export_program.h"
#include "gl_import/import_limits.h"

namespace lampa::cli {

// The one place the environment is read for the loader: every row of loadLimitTable() whose variable is
// set replaces that default. A value that is not a whole number in [1, ceiling] is a UsageError (exit 2).
LoadLimits loadLimitsFromEnvironment();
// LAMPA_MAX_IMAGE_MEMORY and LAMPA_MAX_IMAGE_PIXELS, parsed the same way.
struct CliLimits;
CliLimits limitsFromEnvironment();
// The trace importer's budgets (import-trace, compare TRACE): every row of importLimitTable() whose variable
// is set replaces that default, parsed the same way.
gl_import::ImportLimits importLimitsFromEnvironment();
// export-gl's size budget: LAMPA_MAX_EXPORT_BYTES, parsed the same way.
export_gl::ExportLimits exportLimitsFromEnvironment();

}  // namespace lampa::cli
