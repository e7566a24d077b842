// Placeholder until the compare command lands.
#include "core/error.h"
#include "lampa/commands.h"

namespace lampa::cli {

int compare(int, char**) { throw UsageError("'compare' is not implemented yet"); }

}  // namespace lampa::cli
