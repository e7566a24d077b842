// `lampa compare --merge DIR... --out DIR`: the outputs of the shards of one run (--shard K/N, each on its own
// runner) joined into one results.json, report.html and (--junit) JUnit file, with every case's images copied
// in — the same files an unsharded run writes, timings apart. docs/ci.md, "Shards".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/compare_results.h"
#include "compare/scene_suite.h"

namespace lampa::compare {

// The inverse of toJson(CaseResult) / resultsJson(RunInfo, ...) for what the report and JUnit need.
// Throws InputError naming `where` (the file) and the key for anything not as docs/ci.md says.
CaseResult caseFromJson(const nlohmann::json& j, const std::string& where);
RunInfo runInfoFromJson(const nlohmann::json& j, const std::string& where);

// Reads DIR/results.json of every shard and checks everything before it creates anything: one run (the same
// settings: mode, levels, convention, --size, --background, --float, reference, shard and case count; each
// case of the run's --size), each shard exactly once, all present; every image a plain file inside its shard
// folder (not a symbolic link, not through one), no two images at one path and none at results.json,
// report.html or the --junit file. Refused (InputError, exit 2) naming the shard's results.json and the case
// or key. Then writes the merged files together (io/output_files.h) and prints the suite's summary; a
// failure leaves nothing behind (io/created_folders.h). Returns the merged outcome.
SuiteOutcome mergeShardResults(const std::vector<std::string>& shardDirs, const std::string& outDir,
                               const std::string& junitPath);

}  // namespace lampa::compare
