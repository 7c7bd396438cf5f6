#pragma once
// Internal: the fixed parts of the sequence viewer's page (results/sequence_view.cpp) — its
// error trap, style sheet, body and renderer — kept apart from the C++ that writes the data.

#include <string_view>

namespace motbench {

// Records every JavaScript error and failed resource into window.motbenchErrors (first script).
std::string_view sequence_view_error_trap();
std::string_view sequence_view_style();
// The controls, timeline, panels' container, legend and the self-check's output element.
std::string_view sequence_view_body();
// Reads the JSON of <script id="data"> and draws; with `#selftest=F` it steps the slider to
// frame F, presses the arrow keys and writes what it drew into <pre id="selftest">.
std::string_view sequence_view_script();

}  // namespace motbench
