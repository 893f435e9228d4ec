#include "hlsm/lowlevel/value_iteration_planner.h"
