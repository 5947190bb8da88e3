#pragma once
// A settings summary from the declared options, for a plugin whose extra_info() has nothing to
// add to them:
//
//   std::string extra_info() const override { return describe_options(options(), options_); }

#include <string>

#include "columba/options.hpp"

namespace columba {

// "name = value, ..." for each option `declared` declares, in its order, with the values of
// `values`; unset optional options are left out, and with `changed_only` so is every option at
// its default. Reals print with six significant digits ("xtol_rel = 1e-08"), choices by name.
std::string describe_options(const OptionSet& declared, const Options& values,
                             bool changed_only = false);

}  // namespace columba
