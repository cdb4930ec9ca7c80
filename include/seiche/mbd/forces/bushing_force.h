// A 6-DOF bushing between marker i and marker j: linear translational and rotational stiffness
// and damping matrices, in the frame of marker i. The relative displacement is
// u = Gᵀ(x_j − x_i) and the relative rotation θ = log(Gᵀ H) (G, H the marker orientations);
// the force on j is −G (K_t u + C_t u̇), its moment −G (K_r θ + C_r θ̇), and body i takes the
// exact opposite wrench about x_j, so action and reaction balance.
#pragma once

#include <seiche/mbd/forces/force_element.h>

namespace seiche::mbd
{
  struct BushingProperties
  {
    Eigen::Matrix3d translational_stiffness = Eigen::Matrix3d::Zero(); ///< N/m
    Eigen::Matrix3d rotational_stiffness    = Eigen::Matrix3d::Zero(); ///< N m/rad
    Eigen::Matrix3d translational_damping   = Eigen::Matrix3d::Zero(); ///< N s/m
    Eigen::Matrix3d rotational_damping      = Eigen::Matrix3d::Zero(); ///< N m s/rad

    /// Isotropic bushing: the same stiffness (and damping) on every axis.
    static BushingProperties isotropic(double k_translation, double k_rotation,
                                       double c_translation, double c_rotation);
  };

  class BushingForce : public ForceElement
  {
  public:
    BushingForce(std::string name, const Marker &marker_i, const Marker &marker_j,
                 const BushingProperties &properties);

    std::vector<const Body *> bodies() const override { return {mi.body, mj.body}; }
    void   add_forces(double time, ForceAssembly &assembly) const override;
    double potential_energy() const override;

    /// The wrench the bushing applies on body j, moment about x_j, world frame.
    Wrench wrench_on_j() const;

    const Marker &marker_i() const { return mi; }
    const Marker &marker_j() const { return mj; }

  private:
    struct State;
    State state() const;

    Marker            mi;
    Marker            mj;
    BushingProperties props;
  };
} // namespace seiche::mbd
