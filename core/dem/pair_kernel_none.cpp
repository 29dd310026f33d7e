// Processors other than x86-64: no vector pair kernel, the scalar loop runs everywhere.
#include "dem/pair_kernel.hpp"

namespace soilfabric::dem {

bool pairKernelAvailable() { return false; }

void pairKernel(const PairKernelArrays&, std::int64_t, std::int64_t) {}

}  // namespace soilfabric::dem
