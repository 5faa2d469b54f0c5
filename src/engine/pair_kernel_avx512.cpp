// The pair kernel, 8 pairs per instruction; compiled with -mavx512f and friends (CMakeLists.txt), run only where the CPU has them.
#define GOUGE_PAIR_KERNEL_NS pair_kernel_avx512
#define GOUGE_PAIR_LANES std::experimental::native_simd<double>
#include "engine/pair_kernel_body.h"
