#include "hlsm/eval/report.h"
