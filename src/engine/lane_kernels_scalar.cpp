// The lane kernels (engine/lane_kernels.h) one particle or pair at a time: the reference the SIMD ones must equal bit for bit.
#define GOUGE_LANE_KERNELS_NS lane_kernels_scalar
#define GOUGE_LANES double
#include "engine/lane_kernels_body.h"
