// Finding loops in the data flow between modules. Internal to sfc_manifest.
#pragma once

#include <vector>

#include "sfc/manifest/diagnostic.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::manifest::detail {

// One diagnostic per distinct cycle, naming it in data-flow order ("a -> b -> a") at the input that
// closes it. Inputs referring to unknown modules, the host or the module itself are skipped: they are
// reported elsewhere.
std::vector<Diagnostic> find_dependency_cycles(const std::vector<ModuleSpec>& modules);

}  // namespace sfc::manifest::detail
