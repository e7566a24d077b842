#include "test_paths.h"

// LAMPA_PATH_*: compile definitions of this file only (tests/CMakeLists.txt).
namespace lampa::test {

// Each a function-local static: the tests' parameter lists are built during static initialisation.
const std::string& sourceDirPath() { static const std::string p = LAMPA_PATH_SOURCE_DIR; return p; }
const std::string& lampaBinaryPath() { static const std::string p = LAMPA_PATH_BINARY; return p; }
const std::string& corpusDirPath() { static const std::string p = LAMPA_PATH_CORPUS_DIR; return p; }
const std::string& traceProgramDirPath() { static const std::string p = LAMPA_PATH_TRACE_PROGRAM_DIR; return p; }
const std::string& traceValuesProgramPath() { static const std::string p = LAMPA_PATH_TRACE_VALUES_PROGRAM; return p; }

}  // namespace lampa::test
