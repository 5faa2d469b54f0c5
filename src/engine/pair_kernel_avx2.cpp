// The pair kernel, 4 pairs per instruction; compiled with -mavx2 (CMakeLists.txt), run only where the CPU has it.
#define GOUGE_PAIR_KERNEL_NS pair_kernel_avx2
#define GOUGE_PAIR_LANES std::experimental::native_simd<double>
#include "engine/pair_kernel_body.h"
