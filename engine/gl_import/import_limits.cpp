// The importer's budgets: their names, environment variables and messages (import_limits.h).
#include "gl_import/import_limits.h"

namespace lampa::gl_import {

const std::vector<ImportLimitInfo>& importLimitTable() {
    // One row per ImportLimits field. The variables are read by the lampa CLI only (tools/lampa), never by the
    // library. ceiling: the most the importer honours (counts stay far from overflowing 64 bits; vertices and
    // texels stay addressable by the 32-bit glTF indices and sizes the exporter writes).
    static const std::vector<ImportLimitInfo> table = {
        {"LAMPA_MAX_TRACE_FRAME_CALLS", &ImportLimits::maxFrameCalls, "calls one frame runs", uint64_t(1) << 40},
        {"LAMPA_MAX_TRACE_FRAME_LIST_CALLS", &ImportLimits::maxFrameListCalls, "display lists one frame runs",
         uint64_t(1) << 40},
        {"LAMPA_MAX_TRACE_LIST_EXPANSION", &ImportLimits::maxListExpansion, "calls display lists run in one import",
         uint64_t(1) << 48},
        {"LAMPA_MAX_TRACE_LISTED_CALLS", &ImportLimits::maxListedCalls, "calls held in display lists",
         uint64_t(1) << 32},
        {"LAMPA_MAX_TRACE_FRAME_DRAWS", &ImportLimits::maxFrameDraws, "draws of the imported frame", uint64_t(1) << 32},
        {"LAMPA_MAX_TRACE_FRAME_VERTICES", &ImportLimits::maxFrameVertices, "vertices of the imported frame",
         uint64_t(1) << 32},
        {"LAMPA_MAX_TRACE_TEXEL_BYTES", &ImportLimits::maxTexelBytes, "texel bytes held", uint64_t(1) << 40},
    };
    return table;
}

std::string overBudget(uint64_t ImportLimits::*field, const ImportLimits& limits) {
    for (const ImportLimitInfo& l : importLimitTable())
        if (l.field == field)
            return "over the budget of " + std::to_string(limits.*field) + " (" + l.env + "=N raises it)";
    return "over the budget of " + std::to_string(limits.*field);
}

}  // namespace lampa::gl_import
