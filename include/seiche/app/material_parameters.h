// The `Material` subsection that every scene with an elastic solid shares.
#pragma once

#include <seiche/fe/material.h>

#include <deal.II/base/parameter_handler.h>

namespace seiche::app
{
  /// Declare subsection `Material` (304 stainless steel by default).
  void declare_material_parameters(dealii::ParameterHandler &prm);

  /// Read and check subsection `Material`; errors name the subsection and the property.
  fe::IsotropicElasticMaterial parse_material_parameters(dealii::ParameterHandler &prm);
} // namespace seiche::app
