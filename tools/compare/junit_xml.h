// --junit FILE: the suite as JUnit XML in the Ant/Jenkins form that GitLab and Jenkins read
// (tests/junit.xsd is the schema the tests validate against): one <testsuite>, one <testcase> per case
// (classname: the scene file's stem, name: the stable case name); a failed case has a <failure> naming the
// worst pixel and the count, an error case an <error>, a warning <system-out>.
#pragma once

#include <string>
#include <vector>

#include "compare/compare_results.h"

namespace lampa::compare {

std::string junitXml(const RunInfo& run, const std::vector<CaseResult>& cases);

// &, <, >, " and ' escaped; every character XML 1.0 forbids (C0 controls but tab, LF and CR; U+FFFE, U+FFFF)
// and every byte that is not UTF-8 replaced by U+FFFD: well-formed in text and in attributes, whatever the name.
std::string xmlEscape(const std::string& text);

}  // namespace lampa::compare
