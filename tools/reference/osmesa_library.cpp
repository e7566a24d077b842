#include "reference/osmesa_library.h"

#include <dlfcn.h>

#include <string>
#include <type_traits>

#include "io/error.h"

namespace lampa::reference {
namespace {

OsMesaLibrary open() {
    constexpr const char* kName = "libOSMesa.so.8";
    void* handle = dlopen(kName, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throw DeviceError(std::string("osmesa: cannot open ") + kName + " (libosmesa6): " + (why ? why : "unknown"));
    }
    OsMesaLibrary lib;
    const auto resolve = [&](auto& fn, const char* name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(handle, name));
        if (!fn) throw DeviceError(std::string("osmesa: ") + kName + " has no " + name);
    };
    resolve(lib.createContextAttribs, "OSMesaCreateContextAttribs");
    resolve(lib.destroyContext, "OSMesaDestroyContext");
    resolve(lib.makeCurrent, "OSMesaMakeCurrent");
    resolve(lib.getCurrentContext, "OSMesaGetCurrentContext");
    resolve(lib.pixelStore, "OSMesaPixelStore");
    resolve(lib.getProcAddress, "OSMesaGetProcAddress");
    return lib;
}

}  // namespace

const OsMesaLibrary& osMesa() {
    static const OsMesaLibrary lib = open();  // a failed open throws and is tried again by the next call
    return lib;
}

}  // namespace lampa::reference
