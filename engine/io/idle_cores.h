// How many threads a command may split its own work across without taking cores others are using.
#pragma once

namespace lampa {

// The machine's cores less the runnable threads the kernel counts beyond the caller's own (the "running" of
// /proc/loadavg's "running/total" field, which counts the reading thread), at least 1; the machine's cores
// where /proc/loadavg cannot be read. A snapshot: a machine already busy (ctest -j2 on 2 cores) gets no extra
// threads to contend with what runs there, an idle one gets one per core.
unsigned idleCores();

// The same from /proc/loadavg's text and a core count (the parse, tested alone).
unsigned idleCores(const char* loadavgText, unsigned cores);

}  // namespace lampa
