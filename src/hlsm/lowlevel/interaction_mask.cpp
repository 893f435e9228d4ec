#include "hlsm/lowlevel/interaction_mask.h"
