#pragma once
// Fixture of tools/check_layers.py's test: a geometry may not use one method's own operators.
#include "solvers/mps/operators.hpp"
