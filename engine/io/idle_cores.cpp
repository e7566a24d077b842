#include "io/idle_cores.h"

#include <cstdio>
#include <thread>

namespace lampa {

unsigned idleCores(const char* text, unsigned cores) {
    cores = cores == 0 ? 1 : cores;
    double one, five, fifteen;
    unsigned running = 0, total = 0;
    if (!text || std::sscanf(text, "%lf %lf %lf %u/%u", &one, &five, &fifteen, &running, &total) != 5) return cores;
    const unsigned others = running > 0 ? running - 1 : 0;
    return others >= cores ? 1 : cores - others;
}

unsigned idleCores() {
    const unsigned cores = std::thread::hardware_concurrency();
    char text[128] = {};
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        const size_t n = std::fread(text, 1, sizeof text - 1, f);
        std::fclose(f);
        text[n] = '\0';
        return idleCores(text, cores);
    }
    return cores == 0 ? 1 : cores;
}

}  // namespace lampa
