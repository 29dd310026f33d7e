#pragma once
// A hand-built Frame for render tests: a 5 x 5 x 5 simple cubic stack of spheres in a box
// cell, two sizes, PF and LP in a fixed pattern and a force on every lattice contact that
// grows towards the base. Independent of packing and DEM, so baselines only change when
// drawing changes.

#include <memory>

#include "model/frame.hpp"

namespace soilfabric::test {

inline std::shared_ptr<Frame> syntheticFrame() {
  auto frame = std::make_shared<Frame>();
  frame->stage = "analysis";
  const int n = 5;
  const double spacing = 0.002;  // m, centre to centre
  const double offset = 0.5 * (n - 1) * spacing;
  auto id = [n](int i, int j, int k) { return (k * n + j) * n + i; };
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const bool coarse = (i + j + k) % 2 == 0;
        const Vec3 x(i * spacing - offset, j * spacing - offset, k * spacing - offset);
        frame->particles.add(x, coarse ? 0.001 : 0.0007, 2650.0, coarse ? 0 : 1);
        frame->particles.fabric.back() =
            coarse ? FabricClass::PrimaryFabric : FabricClass::LooseParticle;
      }
    }
  }
  // Lattice neighbours touch through the coarse spheres; forces grow towards the base.
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double fn = 1.0 + (n - 1 - k);
        if (i + 1 < n)
          frame->contacts.push_back({id(i, j, k), id(i + 1, j, k), 0.3 * fn, 0.0, 1e-6});
        if (j + 1 < n)
          frame->contacts.push_back({id(i, j, k), id(i, j + 1, k), 0.3 * fn, 0.0, 1e-6});
        if (k + 1 < n) frame->contacts.push_back({id(i, j, k), id(i, j, k + 1), fn, 0.0, 1e-6});
      }
    }
  }
  // The bottom layer presses on the base wall (wall 4 of the box cell).
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) frame->contacts.push_back({id(i, j, 0), -5, 6.0, 0.0, 1e-6});
  const double half = offset + 0.001;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      WallState w;
      w.point = Vec3::Zero();
      w.point[axis] = side * half;
      w.normal = Vec3::Zero();
      w.normal[axis] = -side;
      frame->walls.push_back(w);
    }
  }
  frame->interval_diameters = {0.002, 0.0014};
  return frame;
}

}  // namespace soilfabric::test
