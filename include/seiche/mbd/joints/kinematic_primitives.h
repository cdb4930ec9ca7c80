// The basic constraint equations between two markers from which the joints are built (Haug,
// Computer-Aided Kinematics and Dynamics of Mechanical Systems, 1989, §3.3): coincident points,
// perpendicular axes ("dot-1") and an axis perpendicular to the marker offset ("dot-2").
// Jacobians use world-frame variations δx (point) and δθ (rotation) through the marker
// Jacobians, so they hold for rigid and flexible bodies alike.
#pragma once

#include <seiche/mbd/assembly.h>
#include <seiche/mbd/body.h>

namespace seiche::mbd::primitives
{
  /// The two markers of a joint, their bodies and their kinematics at the current
  /// configuration (evaluated once for all the equations of a joint).
  struct MarkerPair
  {
    MarkerPair(const Marker &marker_i, const Marker &marker_j);

    const Body            &bi, &bj;
    const MarkerKinematics ki, kj;
  };

  /// Three rows x_i − x_j = 0.
  void coincident_points(const MarkerPair &pair, unsigned row, ConstraintAssembly &assembly);

  /// One row a·b = 0 with a = axis `axis_i` of marker i, b = axis `axis_j` of marker j
  /// (0 x, 1 y, 2 z).
  void perpendicular_axes(const MarkerPair &pair, int axis_i, int axis_j, unsigned row,
                          ConstraintAssembly &assembly);

  /// One row a·(x_j − x_i) − value = 0 with a = axis `axis_i` of marker i.
  void offset_along_axis(const MarkerPair &pair, int axis_i, double value, unsigned row,
                         ConstraintAssembly &assembly);
} // namespace seiche::mbd::primitives
