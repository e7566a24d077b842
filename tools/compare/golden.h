// Golden mode of the scene suite: a case's lampa render judged against DIR/<case name>.png, or written there
// (--update-golden). docs/ci.md, "Golden images".
#pragma once

#include <string>
#include <vector>

#include "compare/compare_results.h"
#include "compare/scene_suite.h"
#include "image/image.h"
#include "io/output_files.h"

namespace lampa::compare {

std::string goldenPathOf(const std::string& goldenDir, const std::string& caseName);

// Judges `lampaImage` against the case's golden (r.goldenPath): a missing golden, or one of another size, is a
// failure naming the file; the heatmap is written as diff-golden.png in caseDir. With --update-golden the
// golden is written through `outputs` when it is new or its pixels changed (r.goldenUpdate says which), and
// the case passes.
void judgeGolden(CaseResult& r, const Image& lampaImage, const TextChunks& provenance, const SuiteOptions& o,
                 const std::string& caseDir, const std::string& outDir, OutputFiles& outputs);

// *.png files in goldenDir that no case of the whole run (every shard) names, sorted.
std::vector<std::string> orphanedGoldens(const std::string& goldenDir, const std::vector<std::string>& caseNames);

}  // namespace lampa::compare
