#include "hlsm/lowlevel/exploration.h"
