// The lane kernels (engine/lane_kernels.h) with the widest SIMD of the build's own target (SSE2 on any x86-64).
#define GOUGE_LANE_KERNELS_NS lane_kernels_portable
#define GOUGE_LANES std::experimental::native_simd<double>
#include "engine/lane_kernels_body.h"
