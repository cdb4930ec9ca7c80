#include "platform_parameters.h"

#include <stdexcept>

namespace seiche::app::platform_scene
{
  void require(const bool ok, const std::string &entry, const std::string &expected)
  {
    if (!ok)
      throw std::invalid_argument("parameter '" + entry + "': expected " + expected);
  }

  Eigen::Vector3d parse_eigen3(const std::string &text, const std::string &entry)
  {
    const auto a = parse_array<3>(text, entry);
    return Eigen::Vector3d(a[0], a[1], a[2]);
  }

  std::filesystem::path superelement_file(dealii::ParameterHandler &prm, const RunContext &context)
  {
    if (prm.get("Model") != "superelement")
      return {};
    require(!prm.get("Superelement file").empty(), "Load cells/Superelement file",
            "a file for Model = superelement");
    const std::filesystem::path file = context.resolve(prm.get("Superelement file"));
    require(std::filesystem::exists(file), "Load cells/Superelement file",
            "an existing file, not '" + file.string() +
              "' (the load-cell reduction scene writes it: seiche prm/loadcell_reduction.prm, "
              "or set Model = rigid)");
    return file;
  }

  void declare_platform_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    prm.enter_subsection("Platform");
    prm.declare_entry("Base radius", "0.5", Double(0), "Radius of the base joint circle (m).");
    prm.declare_entry("Base joint angles", "-10, 10, 110, 130, 230, 250", Anything(),
                      "Angles of the six base joints (degrees), leg order.");
    prm.declare_entry("Platform radius", "0.3", Double(0), "Radius of the top joint circle (m).");
    prm.declare_entry("Platform joint angles", "-50, 50, 70, 170, 190, 290", Anything(),
                      "Angles of the six platform joints (degrees), leg order.");
    prm.declare_entry("Home height", "0.6", Double(0), "Platform joint plane above the base (m).");
    prm.declare_entry("Leg stroke", "0.55, 0.85", Anything(), "Minimum, maximum leg length (m).");
    prm.declare_entry("Cylinder mass", "6", Double(0), "kg per leg.");
    prm.declare_entry("Rod mass", "3", Double(0), "kg per leg.");
    prm.declare_entry("Top plate mass", "40", Double(0), "kg.");
    prm.declare_entry("Top plate size", "0.8, 0.8, 0.03", Anything(), "x, y, thickness (m).");
    prm.leave_subsection();
  }

  mbd::StewartPlatformParameters parse_platform_parameters(dealii::ParameterHandler &prm)
  {
    mbd::StewartPlatformParameters sp;
    prm.enter_subsection("Platform");
    sp.geometry = mbd::StewartGeometry::from_circles(
      prm.get_double("Base radius"),
      parse_array<6>(prm.get("Base joint angles"), "Platform/Base joint angles"),
      prm.get_double("Platform radius"),
      parse_array<6>(prm.get("Platform joint angles"), "Platform/Platform joint angles"),
      prm.get_double("Home height"));
    const auto stroke = parse_array<2>(prm.get("Leg stroke"), "Platform/Leg stroke");
    require(stroke[0] > 0 && stroke[1] > stroke[0], "Platform/Leg stroke", "0 < minimum < maximum");
    sp.geometry.min_leg_length = stroke[0];
    sp.geometry.max_leg_length = stroke[1];
    sp.cylinder_mass           = prm.get_double("Cylinder mass");
    sp.rod_mass                = prm.get_double("Rod mass");
    sp.top_plate_mass          = prm.get_double("Top plate mass");
    sp.top_plate_size = parse_eigen3(prm.get("Top plate size"), "Platform/Top plate size");
    require(sp.top_plate_size.minCoeff() > 0, "Platform/Top plate size", "positive sizes");
    prm.leave_subsection();
    return sp;
  }

  void declare_rig_structure(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    prm.declare_entry("Cell spacing", "0.8, 0.2", Anything(),
                      "Centre distance of the load cells along x and y (m).");
    prm.declare_entry("Jig size", "0.95, 0.3, 0.02", Anything(), "Steel jig plate (m).");
    prm.declare_entry("Jig density", "7850", Double(0), "kg/m³.");
    prm.declare_entry("Tank inner size", "0.874, 0.07, 0.535", Anything(), "L, B, H (m).");
    prm.declare_entry("Tank wall", "0.02", Double(0), "Acrylic wall thickness (m).");
    prm.declare_entry("Tank density", "1180", Double(0), "Acrylic (kg/m³).");
  }

  void parse_rig_structure(dealii::ParameterHandler &prm, mbd::RigParameters &rig)
  {
    const auto spacing = parse_array<2>(prm.get("Cell spacing"), "Rig/Cell spacing");
    rig.cell_spacing_x = spacing[0];
    rig.cell_spacing_y = spacing[1];
    rig.jig_size       = parse_eigen3(prm.get("Jig size"), "Rig/Jig size");
    rig.jig_density    = prm.get_double("Jig density");
    rig.tank_inner     = parse_eigen3(prm.get("Tank inner size"), "Rig/Tank inner size");
    rig.tank_wall      = prm.get_double("Tank wall");
    rig.tank_density   = prm.get_double("Tank density");
  }
} // namespace seiche::app::platform_scene
