// Placeholder until the reference command lands.
#include "core/error.h"
#include "lampa/commands.h"

namespace lampa::cli {

int reference(int, char**) { throw UsageError("'reference' is not implemented yet"); }

}  // namespace lampa::cli
