#include "hlsm/eval/episode_result.h"
