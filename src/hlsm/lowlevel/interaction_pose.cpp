#include "hlsm/lowlevel/interaction_pose.h"
