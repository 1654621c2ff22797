#pragma once
// A deliberately wrong include for the layer check's own test: core may not include driver.
#include "driver/run.hpp"
