// The paths of this build that the tests use. Their values reach test_paths.cpp alone (tests/CMakeLists.txt):
// as compile definitions of every test file, the clone's absolute path made each of those files a ccache miss
// in a fresh clone (tools/ccache_env.sh), the largest part of a CI build.
#pragma once

#include <string>

namespace lampa::test {

const std::string& sourceDirPath();           // the repository (PROJECT_SOURCE_DIR)
const std::string& lampaBinaryPath();         // build/lampa
const std::string& corpusDirPath();           // ../shared/corpus beside the repository
const std::string& traceProgramDirPath();     // the test programs of tests/trace_programs/ ("" when not built)
const std::string& traceValuesProgramPath();  // trace_values among them

}  // namespace lampa::test

#define LAMPA_SOURCE_DIR (::lampa::test::sourceDirPath())
#define LAMPA_BINARY (::lampa::test::lampaBinaryPath())
#define LAMPA_CORPUS_DIR (::lampa::test::corpusDirPath())
#ifdef LAMPA_HAVE_TRACE_PROGRAMS
#define LAMPA_TRACE_PROGRAM_DIR (::lampa::test::traceProgramDirPath())
#define LAMPA_TRACE_VALUES_PROGRAM (::lampa::test::traceValuesProgramPath())
#endif
