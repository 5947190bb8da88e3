#pragma once

namespace columba {

// The Columba release, e.g. "0.1.0".
const char* version();
// The git commit the library was built from ("unknown" outside a git checkout), with a "-dirty"
// suffix when the tree had uncommitted changes at build time.
const char* build_commit();

}  // namespace columba
