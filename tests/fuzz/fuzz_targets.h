// The entry points the fuzzers drive (docs/reliability.md, "Fuzzing"). Each takes any bytes and returns
// normally: lampa's documented refusals (InputError, UsageError; for shard OutputError too) are caught
// here; a crash, a hang, a sanitizer report or any other exception escaping is a finding. The same
// functions replay every kept regression input in ctest (tests/test_fuzz_regressions.cpp), built without
// libFuzzer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lampa::fuzz {

struct Target {
    const char* name;
    void (*run)(const uint8_t* data, size_t size);
};

// gltf: the whole loader (.gltf JSON or .glb by content) through a file, as `lampa render` reads it.
// png: the PNG reader (compare's inputs). state: a viewer state file parsed and applied to the room.
// extension: {"scene": ..., "light": ..., "material": ...} placed as LAMPA_fixed_function objects of a
// fixed valid scene, so every input reaches the extension reader. trace: the apitrace reader from memory and
// its calls through the GL machine (import-trace --skip-unsupported), each frame exported as glTF; the
// fuzzer's mutations are structure-aware (trace_mutator.h). views: a `render --views` file read and checked.
// shard: a shard folder's results.json (with the images it names) merged by `compare --merge` into a fresh
// folder; OutputError is a documented refusal there too (an output refused, exit 4).
const std::vector<Target>& targets();
const Target* findTarget(const std::string& name);

}  // namespace lampa::fuzz
