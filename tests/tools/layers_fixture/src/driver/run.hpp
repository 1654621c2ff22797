#pragma once
// Fixture of tools/check_layers.py's test: a legitimate include (driver -> core).
#include "core/upward.hpp"
