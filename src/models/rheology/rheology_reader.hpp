#pragma once
// Reading the rheology law from the case file, generated from the `Rheology` variant: the
// choices of `material.rheology` are its alternatives' names, the chosen law reads its schema,
// and every other law's keys are set aside (accepted with a warning that names the law), so
// that `--set material.rheology=...` works on a case file that holds several laws' constants.

#include "io/case_reader.hpp"
#include "models/rheology/rheology.hpp"

namespace freshflow {

/// The names of all laws, in the variant's order.
std::vector<std::string> rheology_names();

/// Reads law `name`'s parameters (its schema, and the law's own checks).
Rheology read_rheology_law(io::CaseReader& reader, const std::string& name);

/// Reads `material.rheology` (default "newtonian") and the chosen law.
Rheology read_rheology(io::CaseReader& reader);

}  // namespace freshflow
