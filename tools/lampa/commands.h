// The subcommands of the lampa executable. Each parses its own arguments (argv[0] is the subcommand
// name) and returns an exit code; errors are thrown as lampa::*Error and mapped in main.cpp.
#pragma once

namespace lampa::cli {

int render(int argc, char** argv);     // cmd_render.cpp
int reference(int argc, char** argv);  // cmd_reference.cpp
int compare(int argc, char** argv);    // cmd_compare.cpp
int view(int argc, char** argv);       // cmd_view.cpp
int traceInfo(int argc, char** argv);  // cmd_trace_info.cpp
int importTrace(int argc, char** argv);  // cmd_import_trace.cpp
int bench(int argc, char** argv);        // cmd_bench.cpp
int exportGl(int argc, char** argv);     // cmd_export_gl.cpp
int explainPixel(int argc, char** argv);  // cmd_explain.cpp
int capture(int argc, char** argv);       // cmd_capture.cpp

}  // namespace lampa::cli
