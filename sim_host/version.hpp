// The version of this build: the project's version and the commit it was built from (`git describe`, with
// "-dirty" for uncommitted changes), e.g. "0.1.0 (e752788c1a2b-dirty)". Recorded in every summary.json and
// printed by `vertebra --version`.
#pragma once

namespace vertebra::sim {

extern const char* const kVersion;

}  // namespace vertebra::sim
