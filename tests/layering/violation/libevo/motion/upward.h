#pragma once
// A fixture for the layering check: motion reaching up into evolve must fail it.
#include "libevo/core/fine.h"
#include "libevo/evolve/amplify.h"
