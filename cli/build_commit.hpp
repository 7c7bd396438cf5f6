#pragma once
// The commit `motbench --version` names: `git describe --always --dirty` of the source tree when
// motbench was built (cmake/write_build_commit.cmake), or "unknown" outside a git checkout.

namespace motbench::cli {

const char* build_commit();

}  // namespace motbench::cli
