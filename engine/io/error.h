// Errors are exceptions with context, caught once in each main (tools/lampa/main.cpp), which maps them
// to the documented exit codes (README.md, "Exit codes").
#pragma once

#include <stdexcept>
#include <string>

namespace lampa {

// Bad command line. Exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Two roles of one run name the same file (device and inode: the same path, a hard link or a symlink): an
// output that is also an input, or two outputs. A usage error, exit code 2; the message names both roles
// (docs/reliability.md, "Outputs checked by identity").
struct OutputClash : UsageError {
    using UsageError::UsageError;
};

// Bad input file (scene, PNG, state JSON). The message names the file and the object, e.g.
// "scene.gltf: accessors[3]: byteOffset + size exceeds bufferViews[1]". Exit code 2.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Two images that must be the same size are not (compare: A and B, a render and its golden). An input
// error with its own exit code, 5, so that a script can tell "wrong size" from "different pixels" (1)
// and from an unreadable file (2).
struct SizeMismatchError : InputError {
    using InputError::InputError;
};

// No usable device / driver / display, or a Vulkan or GL call failed. Exit code 3.
struct DeviceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Could not write an output file. Exit code 4.
struct OutputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

namespace exit_code {
inline constexpr int kOk = 0;
inline constexpr int kDifferent = 1;  // compare: over tolerance
inline constexpr int kBadInput = 2;   // usage or input error
inline constexpr int kDevice = 3;     // device, driver or display failure
inline constexpr int kOutput = 4;     // output could not be written
inline constexpr int kSizeMismatch = 5;  // compare: the two images (or a render and its golden) differ in size
inline constexpr int kApproximate = 6;   // compare: no whole scene failed, but a scene is approximate (calls skipped)
inline constexpr int kInternal = 70;  // unexpected internal error (a bug)
}  // namespace exit_code

}  // namespace lampa
