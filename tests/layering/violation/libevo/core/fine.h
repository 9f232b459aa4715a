#pragma once
// A fixture for the layering check: core includes nothing of ours, which is fine.
#include <vector>
