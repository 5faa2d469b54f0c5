// The pair kernel, the widest SIMD of the build's own target (SSE2 on any x86-64).
#define GOUGE_PAIR_KERNEL_NS pair_kernel_portable
#define GOUGE_PAIR_LANES std::experimental::native_simd<double>
#include "engine/pair_kernel_body.h"
