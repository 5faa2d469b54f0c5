// The lane kernels (engine/lane_kernels.h), 4 lanes per instruction; compiled with -mavx2 (CMakeLists.txt), run only where the CPU has it.
#define GOUGE_LANE_KERNELS_NS lane_kernels_avx2
#define GOUGE_LANES std::experimental::native_simd<double>
#include "engine/lane_kernels_body.h"
