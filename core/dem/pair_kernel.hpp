#pragma once
/// \file
/// The frictional, damped pair law, with or without rolling resistance, eight pairs at a time with
/// AVX-512 where the processor has it (checked at run time; other processors keep the
/// scalar loop of simulation.cpp). Every lane does the scalar law's IEEE operations in
/// the scalar law's order, without fused multiply-adds, so both give the same bits
/// (pairKernelMatchesScalarLaw).
///
/// Plain pointers only: the kernel's source is compiled for AVX-512 and must not emit
/// inline functions (Eigen's, the standard library's) that the rest of the program could
/// link to on a processor without it.

#include <cstdint>

namespace soilfabric::dem {

/// What the kernel reads and writes; arrays of three doubles per vector (x, y, z).
struct PairKernelArrays {
  const std::int32_t* pairs;  ///< i, j per pair
  const double* position;     ///< per particle (m)
  const double* velocity;     ///< per particle (m/s)
  const double* spin;         ///< angular velocity per particle (rad/s)
  const double* radius;       ///< per particle (m)
  const double* m_eff;        ///< per pair (kg)
  const double* gn;           ///< normal damping per pair (1/s)
  double* shear;              ///< tangential spring per pair (m), updated
  double* rolling_spring;     ///< per pair (m), updated with `rolling_active`, cleared when apart;
                              ///< read only with `rolling`
  double* overlap;            ///< per pair (m), 0 when apart
  double* fn;                 ///< normal force per pair (N)
  double* result;             ///< per pair: force on i (N), then n x tangential force (N)
  double* rolling_moment;     ///< per pair, on i (N m): written only with `rolling`
  double* force;              ///< per particle (N): each pair's force added to both
  double* torque;             ///< per particle (N m): the pair torques added likewise
  std::int64_t second_below;  ///< added to the second particle only below this
  double kn, kt, gt, mu, dt;  ///< the law (N/m, N/m, 1/s, -, s)
  double kr, eta_mu;          ///< rolling stiffness beta kt (N/m) and cap factor eta mu (-)
  bool tension;               ///< whether the normal force may pull
  bool keep;            ///< store touching pairs' results and normal forces (always with a second
                        ///< particle at or above second_below, whose owner adds them)
  bool rolling;         ///< whether the loop has rolling resistance (moments written)
  bool rolling_active;  ///< beta > 0: the rolling spring works (else the moment is 0)
};

/// Whether this processor runs the kernel (AVX-512 F, DQ and VL).
bool pairKernelAvailable();

/// The law for pairs [begin, end): for a touching pair its overlap, updated springs, (with
/// `rolling`) rolling moment, (with `keep`) result and normal force, and its force and
/// torques added to both particles in reverse list order (the order in which
/// every particle sums its pairs, simulation_forces.cpp); a pair that parted since its last
/// computation gets zeros in all of them.
void pairKernel(const PairKernelArrays& a, std::int64_t begin, std::int64_t end);

}  // namespace soilfabric::dem
