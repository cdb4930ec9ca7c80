#include <seiche/coupling/coupled_body.h>

#include <stdexcept>

namespace seiche::coupling
{
  CoupledBody::CoupledBody(const mbd::Marker &frame, mbd::ExternalWrench &load)
    : frame(frame)
    , load(&load)
  {
    if (frame.body == nullptr || load.bodies().empty() || load.bodies().front() != frame.body)
      throw std::invalid_argument("coupled body: the frame must be a marker of the body the "
                                  "fluid load acts on");
  }

  sph::RigidBodyState CoupledBody::state() const
  {
    const mbd::MarkerKinematics k = frame.body->marker_kinematics(frame);
    const Eigen::VectorXd       v = k.jacobian * frame.body->velocity;
    sph::RigidBodyState         s;
    s.position         = k.position;
    s.rotation         = k.orientation;
    s.velocity         = v.head<3>();
    s.angular_velocity = v.segment<3>(3);
    return s;
  }

  void CoupledBody::apply(const sph::Wrench &w) { load->set(w.force, w.moment); }

  sph::Wrench CoupledBody::applied() const
  {
    sph::Wrench w;
    w.force  = load->force();
    w.moment = load->torque();
    return w;
  }

  sph::RigidBodyState secant_state(const sph::RigidBodyState &s0, const sph::RigidBodyState &s1,
                                   const double dt)
  {
    sph::RigidBodyState s = s0;
    s.velocity            = (s1.position - s0.position) / dt;
    const Eigen::AngleAxisd turn(s1.rotation * s0.rotation.transpose());
    s.angular_velocity = turn.axis() * (turn.angle() / dt);
    return s;
  }
} // namespace seiche::coupling
