// Every option of a problem setup under one name: the contact model plus core's problem options
// (core/problem_option_table.hpp). The CLI generates its flags from this table (`--settle-time`
// for `settle_time`), the experiment spec's `problem:` section takes its names as keys, the
// problem file stores them under "options", and the records' header and the report show them.
#pragma once

#include "imitate/core/option_schema.hpp"
#include "imitate/experiments/problem_setup.hpp"

namespace imitate {

/// contact, then the rows of problemOptionTable().
const OptionTable<ProblemSetup>& problemSetupOptionTable();

/// The CLI flag of an option: "--" + name with '_' written '-' ("--settle-time").
std::string optionFlag(const std::string& name);

}  // namespace imitate
