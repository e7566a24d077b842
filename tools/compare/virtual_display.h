// A private X server for compare's trace mode when no DISPLAY is set: Xvfb started with -displayfd, so
// that it picks a free display number itself and names it once it accepts connections. (xvfb-run -a, used
// before, races with other servers starting at the same moment, and Debian 12's can wait forever when
// Xvfb's ready signal arrives before its `wait`: tools/with_xvfb.sh has the details.)
#pragma once

#include <sys/types.h>

#include <string>

namespace lampa::compare {

class VirtualDisplay {
public:
    // Starts Xvfb with one screen of width x height x 24. Throws DeviceError naming why when Xvfb is not
    // installed, exits or names no display within 60 s.
    VirtualDisplay(int width, int height);
    ~VirtualDisplay();  // stops the server (SIGTERM, then waits for it)
    VirtualDisplay(const VirtualDisplay&) = delete;
    VirtualDisplay& operator=(const VirtualDisplay&) = delete;

    const std::string& name() const { return name_; }  // ":N", for DISPLAY

private:
    pid_t pid_ = -1;
    std::string name_;
};

}  // namespace lampa::compare
