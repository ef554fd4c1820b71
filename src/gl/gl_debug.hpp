// KHR_debug output routed to the library log (Debug builds ask for a debug context).
#pragma once

namespace shadowfit::gl {

// Enables synchronous debug output on the current context and sends every message to the log.
void installDebugOutput();

}  // namespace shadowfit::gl
