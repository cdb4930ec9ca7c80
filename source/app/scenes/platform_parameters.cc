#include "platform_parameters.h"

#include <seiche/app/scenes.h>
#include <seiche/io/superelement_file.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include <stdexcept>

namespace seiche::app::platform_scene
{
  namespace
  {
    Eigen::Vector3d to_eigen(const std::array<double, 3> &a) { return {a[0], a[1], a[2]}; }
  } // namespace

  SuperelementSource::SuperelementSource(const std::filesystem::path &file,
                                         const std::filesystem::path &reduction_prm,
                                         const std::filesystem::path &output)
    : file(file)
    , reduction_prm(reduction_prm)
    , build_file(output / "superelement" / "superelement.h5")
  {
    const auto read = [&](const std::filesystem::path &f) {
      data = std::make_shared<io::SuperelementData>(io::read_superelement_file(f, io::FullField::read));
      what = "reused " + f.string();
    };
    if (reduction_prm.empty())
      {
        read(file);
        return;
      }
    inputs = read_superelement_inputs(reduction_prm);
    const std::string hash = reduction::input_hash(*inputs).hex();
    for (const std::filesystem::path &candidate : {file, build_file})
      if (!candidate.empty() && reduction::superelement_is_current(candidate, hash))
        {
          read(candidate);
          return;
        }
  }

  std::shared_ptr<const io::SuperelementData> SuperelementSource::get()
  {
    if (!data && inputs)
      {
        std::cout << "superelement: "
                  << (file.empty() ? std::string("no file named") :
                                     "'" + file.string() + "' is missing or was made from other inputs")
                  << "; building it from " << reduction_prm.string() << " into "
                  << build_file.string() << std::endl;
        std::filesystem::create_directories(build_file.parent_path());
        data = std::make_shared<io::SuperelementData>(
          reduction::load_or_build_superelement(build_file, *inputs, build_file.parent_path()).data);
        what = "built into " + build_file.string() + " from the inputs of " + reduction_prm.string();
      }
    return data;
  }

  void declare_motion_schedule(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    prm.declare_entry("Period", "1.12", Double(0),
                      "Sway period T (s); also the period for ramp, duration and t/T.");
    prm.declare_entry("Rest time", "1.0", Double(0), "t₀: time at rest before the motion (s).");
    prm.declare_entry("Ramp periods", "1", Double(0),
                      "Length of the C² amplitude ramp in periods; 0 reproduces the paper's "
                      "abrupt start (velocity jump, for comparison only).");
    prm.declare_entry("Periods", "5", Double(0), "Full periods simulated after the ramp.");
  }

  rig::MotionSchedule parse_motion_schedule(dealii::ParameterHandler &prm)
  {
    rig::MotionSchedule s;
    s.period       = prm.get_double("Period");
    s.rest         = prm.get_double("Rest time");
    s.ramp_periods = prm.get_double("Ramp periods");
    s.n_periods    = prm.get_double("Periods");
    s.validate();
    return s;
  }

  void declare_load_cell_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    using dealii::Patterns::Selection;
    prm.enter_subsection("Load cells");
    prm.declare_entry("Model", "rigid", Selection("rigid|superelement"),
                      "rigid: rigid cells on bushings, stress from the influence factors below "
                      "(no reduction needed); superelement: flexible cells from a Craig–Bampton "
                      "file, stress from its stress modes.");
    prm.declare_entry("Superelement file", "", Anything(),
                      "Model = superelement: the HDF5 file of the load-cell reduction scene.");
    prm.declare_entry("Reduction parameter file", "", Anything(),
                      "Model = superelement: the load-cell reduction .prm the superelement is "
                      "made from. Given, the Superelement file is used only when its input hash "
                      "matches that .prm's inputs; otherwise the superelement is built into "
                      "this run's output folder (superelement/). Empty: the Superelement file "
                      "must exist and is used as it is.");
    prm.declare_entry("Damping ratio", "0.02", Double(0, 1),
                      "Stiffness-proportional damping of the flexible cell at its first mode.");
    prm.declare_entry("Damping model", "stiffness proportional",
                      Selection("stiffness proportional|modal"),
                      "Flexible cells: stiffness proportional, C = (2ζ/ω₁) K, the Damping ratio "
                      "at the cell's first mode and rising with frequency; modal, C = M Φ "
                      "diag(2ζω_i) Φᵀ M, the Damping ratio in every mode of the superelement.");
    prm.declare_entry("Rig damping ratio", "0.008", Double(0, 1),
                      "Rayleigh damping αM + βK of the cells, jig, tank and cargo relative to "
                      "the top plate, this ζ at two of the rig's modes; 0: none. For bolted "
                      "steel, 0.008: EN 1991-1-4:2005 Annex F, Table F.2, logarithmic decrement "
                      "δ_s = 0.05 for steel bridges with ordinary bolts (0.03 with "
                      "high-resistance bolts, 0.02 welded), ζ = δ_s/(2π).");
    prm.declare_entry("Rig damping modes", "1, 2", numbers_pattern(2, 2),
                      "The two rig modes (counted from 1, as in report.md's Rig modes table) "
                      "where the Rig damping ratio is set.");
    prm.declare_entry("Rigid cell mass", "0.35", Double(0), "kg.");
    prm.declare_entry("Rigid cell size", "0.0508, 0.0127, 0.0762", numbers_pattern(3, 3),
                      "Outer size, load axis last (m).");
    prm.declare_entry("Bushing stiffness", "1e9, 1e7", numbers_pattern(2, 2),
                      "Translational (N/m) and rotational (N m/rad): stiff enough to act as "
                      "nearly fixed, as in the paper.");
    prm.declare_entry("Bushing damping", "2e4, 2e2", numbers_pattern(2, 2),
                      "Translational (N s/m) and rotational (N m s/rad).");
    prm.declare_entry("Hot-spot stress per axial force", "66220", Double(0),
                      "Rigid cells: hot-spot von Mises per N of axial force (Pa/N), from the "
                      "load-cell static scene; 0: no stresses.");
    prm.declare_entry("Hot-spot stress per side force", "302200", Double(0),
                      "Rigid cells: hot-spot von Mises per N of side force (Pa/N), from the "
                      "load-cell static scene (weak axis).");
    prm.declare_entry("Rated capacity", "1961.33", Double(0), "N (200 kgf).");
    prm.declare_entry("Safe overload", "1.5", Double(0), "Fraction of the rated capacity.");
    prm.declare_entry("Side load limit", "0.1", Double(0),
                      "Side load allowed, as a fraction of the rated capacity.");
    prm.leave_subsection();
  }

  LoadCellSettings parse_load_cell_parameters(dealii::ParameterHandler &prm,
                                              const RunContext &context, rig::RigParameters &rig)
  {
    LoadCellSettings s;
    prm.enter_subsection("Load cells");
    if (prm.get("Model") == "superelement")
      {
        const std::string file = prm.get("Superelement file"), reduction = prm.get("Reduction parameter file");
        require(!file.empty() || !reduction.empty(), "Load cells/Superelement file",
                "a file (or a Reduction parameter file) for Model = superelement");
        const std::filesystem::path given = file.empty() ? std::filesystem::path() : context.resolve(file);
        std::filesystem::path       reduction_prm;
        if (!reduction.empty())
          {
            reduction_prm = context.resolve(reduction);
            require(std::filesystem::is_regular_file(reduction_prm), "Load cells/Reduction parameter file",
                    "an existing load-cell reduction .prm, not '" + reduction_prm.string() + "'");
          }
        else
          require(std::filesystem::exists(given), "Load cells/Superelement file",
                  "an existing file, not '" + given.string() +
                    "' (the load-cell reduction scene writes it: seiche prm/loadcell_reduction.prm; "
                    "or name that .prm in Reduction parameter file; or set Model = rigid)");
        try
          {
            s.superelement = SuperelementSource(given, reduction_prm, context.output_directory);
          }
        catch (const std::exception &e)
          {
            throw std::invalid_argument(std::string("Load cells/Reduction parameter file: ") + e.what());
          }
      }
    rig.cell_damping_ratio = prm.get_double("Damping ratio");
    rig.cell_damping_model = prm.get("Damping model") == "modal" ?
                               mbd::ElasticDamping::modal :
                               mbd::ElasticDamping::stiffness_proportional;
    rig.structural_damping.damping_ratio = prm.get_double("Rig damping ratio");
    const auto modes = get_vector<2>(prm, "Load cells/Rig damping modes");
    require(modes[0] >= 1 && modes[1] >= 1 && modes[0] != modes[1] &&
              modes[0] == std::floor(modes[0]) && modes[1] == std::floor(modes[1]),
            "Load cells/Rig damping modes", "two different mode numbers from 1");
    rig.structural_damping.tuning_modes = {{static_cast<unsigned>(modes[0]),
                                            static_cast<unsigned>(modes[1])}};
    rig.cell_mass          = prm.get_double("Rigid cell mass");
    rig.cell_size = to_eigen(get_vector<3>(prm, "Load cells/Rigid cell size"));
    require(rig.cell_size.minCoeff() > 0, "Load cells/Rigid cell size", "positive sizes");
    const auto k = get_vector<2>(prm, "Load cells/Bushing stiffness");
    const auto d = get_vector<2>(prm, "Load cells/Bushing damping");
    require(k[0] > 0 && k[1] > 0, "Load cells/Bushing stiffness", "stiffnesses > 0");
    require(d[0] >= 0 && d[1] >= 0, "Load cells/Bushing damping", "dampings >= 0");
    rig.bushing = mbd::BushingProperties::isotropic(k[0], k[1], d[0], d[1]);
    s.stress_model.per_axial_force = prm.get_double("Hot-spot stress per axial force");
    s.stress_model.per_side_force  = prm.get_double("Hot-spot stress per side force");
    s.rating.rated_capacity        = prm.get_double("Rated capacity");
    s.rating.safe_overload         = prm.get_double("Safe overload");
    s.rating.side_load_limit       = prm.get_double("Side load limit");
    prm.leave_subsection();
    s.rating.validate();
    return s;
  }

  void declare_assessment_criteria(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    prm.enter_subsection("Material");
    prm.declare_entry("Yield strength", "215e6", Double(0), "Pa (304 stainless).");
    prm.declare_entry("Ultimate strength", "505e6", Double(0), "Pa.");
    prm.declare_entry("Required safety factor", "1.5", Double(0), "On yield.");
    prm.declare_entry("Rule", "", Anything(), "The rule or standard of the safety factor.");
    prm.leave_subsection();

    prm.enter_subsection("Bolts");
    prm.declare_entry("Size", "M12", Anything(), "Name for the report.");
    prm.declare_entry("Diameter", "0.012", Double(0), "d (m).");
    prm.declare_entry("Pitch", "0.00175", Double(0), "P (m).");
    prm.declare_entry("Grade", "A2-70", Anything(), "Name for the report.");
    prm.declare_entry("Yield strength", "450e6", Double(0), "R_p0.2 (Pa).");
    prm.declare_entry("Tensile strength", "700e6", Double(0), "R_m (Pa).");
    prm.declare_entry("Preload", "20e3", Double(0), "F_V (N).");
    prm.declare_entry("Thread friction", "0.15", Double(0), "μ_G.");
    prm.declare_entry("Interface friction", "0.15", Double(0), "μ_T.");
    prm.declare_entry("Load factor", "0.1", Double(0, 1), "Φ_n.");
    prm.declare_entry("Engaged length", "0.012", Double(0), "m_eff (m).");
    prm.declare_entry("Internal thread shear strength", "300e6", Double(0), "τ_B (Pa).");
    prm.declare_entry("Face width", "0.0127", Double(0), "D_A (m).");
    prm.declare_entry("Required slip safety", "1.2", Double(0), "S_G.");
    prm.leave_subsection();

    prm.enter_subsection("Fatigue");
    prm.declare_entry("S-N points", "1e3, 454e6, 1e6, 200e6", numbers_pattern(4, 4),
                      "N1, S_a1, N2, S_a2 of the Basquin line (cycles, Pa).");
    prm.declare_entry("Endurance limit", "200e6", Double(0), "Amplitude (Pa).");
    prm.declare_entry("Source", "", Anything(), "Where the curve comes from.");
    prm.leave_subsection();
  }

  rig::AssessmentCriteria parse_assessment_criteria(dealii::ParameterHandler &prm,
                                                    const rig::CellRating   &rating)
  {
    rig::AssessmentCriteria c;
    c.cell = rating;
    prm.enter_subsection("Material");
    c.strength.yield_strength         = prm.get_double("Yield strength");
    c.strength.ultimate_strength      = prm.get_double("Ultimate strength");
    c.strength.required_safety_factor = prm.get_double("Required safety factor");
    c.strength.rule                   = prm.get("Rule");
    prm.leave_subsection();
    require(c.strength.ultimate_strength >= c.strength.yield_strength && c.strength.yield_strength > 0,
            "Material/Ultimate strength", "a strength at or above the yield strength");
    c.strength.validate();

    prm.enter_subsection("Bolts");
    auto &b                          = c.bolt;
    b.size                           = prm.get("Size");
    b.diameter                       = prm.get_double("Diameter");
    b.pitch                          = prm.get_double("Pitch");
    b.grade                          = prm.get("Grade");
    b.yield_strength                 = prm.get_double("Yield strength");
    b.tensile_strength               = prm.get_double("Tensile strength");
    b.preload                        = prm.get_double("Preload");
    b.thread_friction                = prm.get_double("Thread friction");
    b.interface_friction             = prm.get_double("Interface friction");
    b.load_factor                    = prm.get_double("Load factor");
    b.engaged_length                 = prm.get_double("Engaged length");
    b.internal_thread_shear_strength = prm.get_double("Internal thread shear strength");
    b.face_width                     = prm.get_double("Face width");
    b.required_slip_safety           = prm.get_double("Required slip safety");
    prm.leave_subsection();
    b.validate();

    prm.enter_subsection("Fatigue");
    const auto sn = get_vector<4>(prm, "Fatigue/S-N points");
    c.sn.cycles_1 = sn[0], c.sn.amplitude_1 = sn[1], c.sn.cycles_2 = sn[2], c.sn.amplitude_2 = sn[3];
    c.sn.endurance_limit   = prm.get_double("Endurance limit");
    c.sn.source            = prm.get("Source");
    c.sn.ultimate_strength = c.strength.ultimate_strength;
    prm.leave_subsection();
    c.sn.validate();
    return c;
  }

  void declare_design_stress_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Selection;
    prm.declare_entry("Design stress", "auto", Selection("auto|gumbel|maximum"),
                      "The stress the verdict judges. maximum: the largest hot-spot peak after "
                      "the ramp (an extreme value, which round-off moves by several per cent). "
                      "gumbel: the return level for the Test duration of a Gumbel law fitted "
                      "to the per-period peaks by maximum likelihood (Coles 2001, §3.3), its "
                      "confidence interval's upper half added to the band; at least 3 periods. "
                      "auto: gumbel where the run has at least 3 periods of varying peaks, "
                      "else maximum.");
    prm.declare_entry("Test duration", "0", Double(0),
                      "Design stress = gumbel: the test the return level is for (s); 0: the "
                      "run's periods after the ramp.");
    prm.declare_entry("Design confidence", "0.95", Double(0, 1),
                      "Two-sided level of the design stress's interval (delta method).");
    prm.declare_entry("Low-pass cutoff", "10", Double(0),
                      "Per-period peaks are also reported low-passed: zero-phase 2nd-order "
                      "Butterworth, cut-off (Hz) meant to lie below the rig's first mode; 0: none.");
  }

  void parse_design_stress_parameters(dealii::ParameterHandler &prm,
                                      const rig::MotionSchedule &schedule,
                                      rig::AssessmentCriteria   &criteria)
  {
    const std::string rule = prm.get("Design stress");
    criteria.design_stress = rule == "gumbel"  ? rig::DesignStressRule::gumbel :
                             rule == "maximum" ? rig::DesignStressRule::maximum :
                                                 rig::DesignStressRule::automatic;
    rig::PeriodPeakSettings &p = criteria.statistics;
    p.test_duration   = prm.get_double("Test duration");
    p.confidence      = prm.get_double("Design confidence");
    p.low_pass_cutoff = prm.get_double("Low-pass cutoff");
    p.validate();
    require(p.test_duration == 0 || p.test_duration > schedule.period, "Assessment/Test duration",
            "0 or a duration longer than one period");
    if (criteria.design_stress == rig::DesignStressRule::gumbel)
      require(schedule.n_periods >= 3, "Motion/Periods", "at least 3 periods for Design stress = gumbel");
  }

  void declare_platform_motion(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    using dealii::Patterns::Selection;
    prm.declare_entry("Type", "sway", Selection("sway|harmonic|table"),
                      "sway: x = A sin(2π(t − t₀)/T) (the paper's); harmonic: sums of sines "
                      "of any of the six motions, each with its phase; table: a file of poses.");
    prm.declare_entry("Amplitude", "0.087", Double(0), "Type = sway: amplitude A (m).");
    prm.declare_entry("Harmonic terms", "", Anything(),
                      "Type = harmonic: 'dof: amplitude, period, phase' items separated by "
                      "';', dof one of x y z (m) roll pitch yaw (rad), phase in rad; the ramp "
                      "is Ramp periods (0: none, a term then holds A sin(phase) until t₀).");
    prm.declare_entry("Table file", "", Anything(),
                      "Type = table: rows 'time x y z roll pitch yaw' (s, m, rad), relative "
                      "to this file's folder; interpolated with continuous velocity and "
                      "acceleration (README.md, Motion tables).");
  }

  PlatformMotionInput parse_platform_motion(dealii::ParameterHandler &prm, const RunContext &context,
                                            const rig::MotionSchedule &schedule, const bool slice_2d)
  {
    const std::vector<std::string> dofs = {"x", "y", "z", "roll", "pitch", "yaw"};
    // A 2-D slice of the tank lies in the x–z plane: it can translate in x and z and pitch.
    const auto in_slice = [](const unsigned dof) { return dof == 0 || dof == 2 || dof == 4; };
    PlatformMotionInput m;
    m.type = prm.get("Type");
    if (m.type == "table")
      {
        const std::string file = prm.get("Table file");
        require(!file.empty(), "Motion/Table file", "a file for Type = table");
        std::shared_ptr<const mbd::TabulatedMotion> table;
        try
          {
            table = std::make_shared<mbd::TabulatedMotion>(context.resolve(file));
          }
        catch (const std::invalid_argument &e)
          {
            throw ParameterError::problem("Motion/Table file",
                                          std::string("Motion/Table file: ") + e.what());
          }
        require(table->table().end_time() >= schedule.end_time(), "Motion/Table file",
                "a table reaching the run's end, " + std::to_string(schedule.end_time()) +
                  " s (it ends at " + std::to_string(table->table().end_time()) + " s)");
        const MotionTable::Vector6 largest = table->table().max_abs_value();
        for (unsigned dof = 0; dof < 6; ++dof)
          require(!slice_2d || in_slice(dof) || largest[dof] == 0, "Motion/Table file",
                  "a table moving the 2-D slice in x, z and pitch only (" + dofs[dof] +
                    " not 0)");
        m.motion      = table;
        m.description = "'table' " + context.resolve(file).string();
        return m;
      }
    std::vector<mbd::HarmonicMotion::Term> terms;
    if (m.type == "sway")
      {
        m.amplitude   = prm.get_double("Amplitude");
        terms         = {{0, m.amplitude, schedule.period, 0.0}};
        m.description = "'sway'";
      }
    else
      {
        for (const auto &[name, values] :
             parse_named_lists(prm.get("Harmonic terms"), "Motion/Harmonic terms"))
          {
            const auto it = std::find(dofs.begin(), dofs.end(), name);
            require(it != dofs.end(), "Motion/Harmonic terms",
                    "dof names x y z roll pitch yaw, not '" + name + "'");
            const auto dof = static_cast<unsigned>(it - dofs.begin());
            require(!slice_2d || in_slice(dof), "Motion/Harmonic terms",
                    "terms in x, z and pitch only for the 2-D slice, not '" + name + "'");
            require(values.size() == 3, "Motion/Harmonic terms", "'" + name + ": amplitude, period, phase'");
            const std::vector<double> v = parse_numbers(values[0] + "," + values[1] + "," + values[2],
                                                        "Motion/Harmonic terms", 3, 3);
            require(v[1] > 0, "Motion/Harmonic terms", "periods > 0");
            terms.push_back({dof, v[0], v[1], v[2]});
          }
        require(!terms.empty(), "Motion/Harmonic terms", "at least one term");
        m.description = "'harmonic' " + prm.get("Harmonic terms");
      }
    m.motion = std::make_shared<mbd::HarmonicMotion>(terms, schedule.rest,
                                                     schedule.ramp_periods * schedule.period);
    return m;
  }

  void declare_platform_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    prm.enter_subsection("Platform");
    prm.declare_entry("Base radius", "0.5", Double(0), "Radius of the base joint circle (m).");
    prm.declare_entry("Base joint angles", "-10, 10, 110, 130, 230, 250", numbers_pattern(6, 6),
                      "Angles of the six base joints (degrees), leg order.");
    prm.declare_entry("Platform radius", "0.3", Double(0), "Radius of the top joint circle (m).");
    prm.declare_entry("Platform joint angles", "-50, 50, 70, 170, 190, 290", numbers_pattern(6, 6),
                      "Angles of the six platform joints (degrees), leg order.");
    prm.declare_entry("Home height", "0.6", Double(0), "Platform joint plane above the base (m).");
    prm.declare_entry("Leg stroke", "0.55, 0.85", numbers_pattern(2, 2), "Minimum, maximum leg length (m).");
    prm.declare_entry("Cylinder mass", "6", Double(0), "kg per leg.");
    prm.declare_entry("Rod mass", "3", Double(0), "kg per leg.");
    prm.declare_entry("Top plate mass", "40", Double(0), "kg.");
    prm.declare_entry("Top plate size", "0.8, 0.8, 0.03", numbers_pattern(3, 3), "x, y, thickness (m).");
    prm.leave_subsection();
  }

  mbd::StewartPlatformParameters parse_platform_parameters(dealii::ParameterHandler &prm)
  {
    mbd::StewartPlatformParameters sp;
    prm.enter_subsection("Platform");
    sp.geometry = mbd::StewartGeometry::from_circles(
      prm.get_double("Base radius"),
      get_vector<6>(prm, "Platform/Base joint angles"),
      prm.get_double("Platform radius"),
      get_vector<6>(prm, "Platform/Platform joint angles"),
      prm.get_double("Home height"));
    const auto stroke = get_vector<2>(prm, "Platform/Leg stroke");
    require(stroke[0] > 0 && stroke[1] > stroke[0], "Platform/Leg stroke", "0 < minimum < maximum");
    sp.geometry.min_leg_length = stroke[0];
    sp.geometry.max_leg_length = stroke[1];
    sp.cylinder_mass           = prm.get_double("Cylinder mass");
    sp.rod_mass                = prm.get_double("Rod mass");
    sp.top_plate_mass          = prm.get_double("Top plate mass");
    sp.top_plate_size = to_eigen(get_vector<3>(prm, "Platform/Top plate size"));
    require(sp.top_plate_size.minCoeff() > 0, "Platform/Top plate size", "positive sizes");
    prm.leave_subsection();
    return sp;
  }

  void declare_rig_structure(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    prm.declare_entry("Cell spacing", "0.8, 0.2", numbers_pattern(2, 2),
                      "Centre distance of the load cells along x and y (m).");
    prm.declare_entry("Jig size", "0.95, 0.3, 0.02", numbers_pattern(3, 3), "Steel jig plate (m).");
    prm.declare_entry("Jig density", "7850", Double(0), "kg/m³.");
    prm.declare_entry("Tank inner size", "0.874, 0.07, 0.535", numbers_pattern(3, 3), "L, B, H (m).");
    prm.declare_entry("Tank wall", "0.02", Double(0), "Acrylic wall thickness (m).");
    prm.declare_entry("Tank density", "1180", Double(0), "Acrylic (kg/m³).");
  }

  void parse_rig_structure(dealii::ParameterHandler &prm, rig::RigParameters &rig)
  {
    const auto spacing = get_vector<2>(prm, "Rig/Cell spacing");
    rig.cell_spacing_x = spacing[0];
    rig.cell_spacing_y = spacing[1];
    rig.jig_size       = to_eigen(get_vector<3>(prm, "Rig/Jig size"));
    rig.jig_density    = prm.get_double("Jig density");
    rig.tank_inner     = to_eigen(get_vector<3>(prm, "Rig/Tank inner size"));
    rig.tank_wall      = prm.get_double("Tank wall");
    rig.tank_density   = prm.get_double("Tank density");
    require(rig.tank_inner.minCoeff() > 0, "Rig/Tank inner size", "positive sizes");
  }
} // namespace seiche::app::platform_scene
