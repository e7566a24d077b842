// Placeholder until the view command lands.
#include "core/error.h"
#include "lampa/commands.h"

namespace lampa::cli {

int view(int, char**) { throw UsageError("'view' is not implemented yet"); }

}  // namespace lampa::cli
