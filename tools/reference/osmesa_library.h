// libOSMesa opened on first use (dlopen) instead of linked: it pulls in LLVM, whose start-up (its static
// constructors) cost every lampa process about 18 ms, though most never draw with GL (measured: an empty
// program linked with -lOSMesa starts in 18.3 ms of CPU, one without in 0.35 ms; `perf stat -r 20`).
#pragma once

#include <GL/osmesa.h>

namespace lampa::reference {

struct OsMesaLibrary {
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetCurrentContext) getCurrentContext = nullptr;
    decltype(&OSMesaPixelStore) pixelStore = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
};

// The library's entry points, opened once per process and kept open (unloading LLVM is not safe); throws
// DeviceError naming libOSMesa.so.8 (Debian's libosmesa6) when it cannot be opened or lacks one of them.
const OsMesaLibrary& osMesa();

}  // namespace lampa::reference
