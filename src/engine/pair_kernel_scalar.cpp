// The pair kernel, one pair at a time: the reference the SIMD kernels must equal bit for bit.
#define GOUGE_PAIR_KERNEL_NS pair_kernel_scalar
#define GOUGE_PAIR_LANES double
#include "engine/pair_kernel_body.h"
