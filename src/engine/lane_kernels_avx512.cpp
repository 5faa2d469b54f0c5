// The lane kernels (engine/lane_kernels.h), 8 lanes per instruction; compiled with -mavx512f and friends (CMakeLists.txt), run only where the CPU has them.
#define GOUGE_LANE_KERNELS_NS lane_kernels_avx512
#define GOUGE_LANES std::experimental::native_simd<double>
#include "engine/lane_kernels_body.h"
