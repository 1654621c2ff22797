#pragma once
// Fixture of tools/check_layers.py's test: a method's own file.
