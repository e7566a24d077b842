// lampa bench's report (compare/bench_run.h): the text table, ratios first (absolute times on these shared
// machines drift 1.5x in a session; ratios measured in one interleaved run hold), and the JSON for machines
// (schema "lampa-bench/1", documented in docs/performance.md).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "compare/bench_run.h"

namespace lampa::bench {

std::string benchTable(const BenchResult& result);
nlohmann::json benchJson(const BenchResult& result);

}  // namespace lampa::bench
