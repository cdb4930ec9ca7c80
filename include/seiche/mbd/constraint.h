// Algebraic constraints Φ(q, t) = 0 (paper eq. 8), enforced with Lagrange multipliers in the
// equations of motion (paper eq. 11). Each constraint adds its residual and its Jacobian
// Φ_q with respect to the body velocity coordinates; the integrator enforces Φ at position
// level (index 3).
#pragma once

#include <seiche/mbd/assembly.h>
#include <seiche/mbd/body.h>

#include <functional>
#include <string>
#include <vector>

namespace seiche::mbd
{
  /// A prescribed function of time (driving constraints).
  using TimeFunction = std::function<double(double)>;

  class Constraint
  {
  public:
    explicit Constraint(std::string name) : constraint_name(std::move(name)) {}
    virtual ~Constraint() = default;

    const std::string &name() const { return constraint_name; }

    virtual unsigned                 n_equations() const = 0;
    virtual std::vector<const Body *> bodies() const     = 0;

    /// Add Φ(q, t) to rows first_row… of `assembly` and its Jacobian blocks.
    virtual void evaluate(double time, unsigned first_row, ConstraintAssembly &assembly) const = 0;

  private:
    std::string constraint_name;
  };

  /// A constraint between two markers, i on one body and j on another.
  class MarkerPairConstraint : public Constraint
  {
  public:
    MarkerPairConstraint(std::string name, const Marker &marker_i, const Marker &marker_j);

    std::vector<const Body *> bodies() const override { return {mi.body, mj.body}; }

  protected:
    Marker mi;
    Marker mj;
  };
} // namespace seiche::mbd
