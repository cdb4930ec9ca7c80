// A prescribed rigid motion read from a table, one format for every scene that moves a body
// by a formula (the tank of the sloshing scenes, sph::PrescribedSway's companion, and the
// platform of the platform scenes, mbd::TabulatedMotion): header only, Eigen only, so that
// sph and mbd share it without seeing each other (doc/design.md).
//
// Format (README.md, "Motion tables"): one row per time, `time x y z roll pitch yaw` (s, m,
// rad; roll, pitch, yaw as in seiche/base/roll_pitch_yaw.h), separated by blanks or commas;
// blank lines and lines starting with '#' are skipped, and so is one header line of names
// before the first row. Times strictly increase; every value is a finite number.
//
// Interpolation: position, velocity and acceleration continuous. Inside the table the curve
// is the cubic spline through the rows with zero end velocities (C², acceleration piecewise
// linear); in the first and last intervals a quintic Hermite piece matches it at the inner
// knot and brings velocity and acceleration to zero at the end rows, so the pose held before
// the first and after the last row joins the curve with continuous velocity and
// acceleration. A table therefore starts and ends at rest; it should start at rest by
// itself (a few rows of constant pose), or the first interval carries the start-up.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace seiche
{
  class MotionTable
  {
  public:
    using Vector6 = Eigen::Matrix<double, 6, 1>;

    /// Reads and checks `file`; throws std::invalid_argument naming the file, the line and
    /// what was expected: a row without 7 numbers (a missing or extra column), a value that
    /// is not a finite number (NaN, inf), times that do not increase (unsorted), two rows at
    /// one time (a jump: a step of the pose, which no continuous motion can follow), fewer
    /// than 3 rows.
    explicit MotionTable(const std::filesystem::path &file)
      : source("motion table '" + file.string() + "'")
    {
      std::ifstream in(file);
      if (!in)
        throw std::invalid_argument(source + " cannot be read");
      std::vector<double>  t;
      std::vector<Vector6> v;
      bool                 header_seen = false;
      std::string          line;
      int                  line_number = 0;
      static const char   *names[7]    = {"time", "x", "y", "z", "roll", "pitch", "yaw"};
      while (std::getline(in, line))
        {
          ++line_number;
          std::replace(line.begin(), line.end(), ',', ' ');
          const auto first = line.find_first_not_of(" \t\r");
          if (first == std::string::npos || line[first] == '#')
            continue;
          if (t.empty() && !header_seen &&
              std::isalpha(static_cast<unsigned char>(line[first])) &&
              line.compare(first, 3, "nan") != 0 && line.compare(first, 3, "inf") != 0)
            {
              header_seen = true;
              continue;
            }
          std::istringstream       row(line);
          std::vector<std::string> tokens;
          for (std::string token; row >> token;)
            tokens.push_back(token);
          const std::string where = source + ", line " + std::to_string(line_number) + ": ";
          if (tokens.size() != 7)
            throw std::invalid_argument(where + "expected 7 numbers (time x y z roll pitch yaw), "
                                                "found " +
                                        std::to_string(tokens.size()));
          double values[7];
          for (int c = 0; c < 7; ++c)
            {
              char *end = nullptr;
              values[c] = std::strtod(tokens[c].c_str(), &end);
              if (end == tokens[c].c_str() || *end != '\0')
                throw std::invalid_argument(where + "column '" + names[c] + "' is '" + tokens[c] +
                                            "', expected a number");
              if (!std::isfinite(values[c]))
                throw std::invalid_argument(where + "column '" + names[c] + "' is '" + tokens[c] +
                                            "', expected a finite number");
            }
          if (!t.empty() && values[0] == t.back())
            throw std::invalid_argument(where + "a jump: a second row at t = " + tokens[0] +
                                        " s (a step of the pose; the motion must be "
                                        "continuous, give the step a duration)");
          if (!t.empty() && values[0] < t.back())
            throw std::invalid_argument(where + "times must increase (unsorted): t = " +
                                        tokens[0] + " s after t = " + std::to_string(t.back()) +
                                        " s");
          t.push_back(values[0]);
          Vector6 pose;
          for (int c = 0; c < 6; ++c)
            pose[c] = values[c + 1];
          v.push_back(pose);
        }
      if (t.size() < 3)
        throw std::invalid_argument(source + " is too short: " + std::to_string(t.size()) +
                                    " rows, expected at least 3 (time x y z roll pitch yaw)");
      build(std::move(t), std::move(v));
    }

    /// A table given in memory (times strictly increasing, at least 3 rows).
    MotionTable(std::vector<double> t, std::vector<Vector6> v, std::string name = "motion table")
      : source(std::move(name))
    {
      if (t.size() != v.size() || t.size() < 3)
        throw std::invalid_argument(source + ": expected at least 3 rows");
      for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
          throw std::invalid_argument(source + ": times must increase");
      build(std::move(t), std::move(v));
    }

    double start_time() const { return times.front(); }
    double end_time() const { return times.back(); }
    std::size_t n_rows() const { return times.size(); }
    const std::string &name() const { return source; }

    /// The pose (x y z roll pitch yaw) at t and its first and second time derivatives.
    void evaluate(const double t, Vector6 &value, Vector6 &rate, Vector6 &rate2) const
    {
      rate.setZero();
      rate2.setZero();
      if (t <= times.front())
        {
          value = positions.front();
          return;
        }
      if (t >= times.back())
        {
          value = positions.back();
          return;
        }
      const std::size_t k =
        std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
      const double H = times[k + 1] - times[k], u = (t - times[k]) / H;
      const Vector6 &p0 = positions[k], &p1 = positions[k + 1], &v0 = velocities[k],
                    &v1 = velocities[k + 1], &a0 = accelerations[k], &a1 = accelerations[k + 1];
      // Quintic Hermite in u = (t − t_k)/H matching p, v, a at both knots.
      const Vector6 c0 = p0, c1 = v0 * H, c2 = 0.5 * a0 * H * H;
      const Vector6 c3 = 10. * (p1 - p0) - (6. * v0 + 4. * v1) * H - 0.5 * (3. * a0 - a1) * H * H;
      const Vector6 c4 = -15. * (p1 - p0) + (8. * v0 + 7. * v1) * H + 0.5 * (3. * a0 - 2. * a1) * H * H;
      const Vector6 c5 = 6. * (p1 - p0) - 3. * (v0 + v1) * H - 0.5 * (a0 - a1) * H * H;
      value = c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
      rate  = (c1 + u * (2. * c2 + u * (3. * c3 + u * (4. * c4 + u * 5. * c5)))) / H;
      rate2 = (2. * c2 + u * (6. * c3 + u * (12. * c4 + u * 20. * c5))) / (H * H);
    }

    /// The largest |value| and |rate| of each column over the table (rates sampled at 16
    /// points per interval), e.g. for a domain's margin or a speed of sound.
    Vector6 max_abs_value() const
    {
      Vector6 m = Vector6::Zero();
      for (const Vector6 &p : positions)
        m = m.cwiseMax(p.cwiseAbs());
      return m;
    }
    Vector6 max_abs_rate() const
    {
      Vector6 m = Vector6::Zero(), p, v, a;
      for (std::size_t k = 0; k + 1 < times.size(); ++k)
        for (int j = 0; j < 16; ++j)
          {
            evaluate(times[k] + (j + 0.5) / 16. * (times[k + 1] - times[k]), p, v, a);
            m = m.cwiseMax(v.cwiseAbs());
          }
      return m;
    }

    Vector6 value(const double t) const
    {
      Vector6 p, v, a;
      evaluate(t, p, v, a);
      return p;
    }

  private:
    /// The clamped cubic spline's knot velocities and accelerations (second derivatives
    /// M_i from the tridiagonal system of the spline with s′ = 0 at both ends), then zero
    /// accelerations at the end rows.
    void build(std::vector<double> t, std::vector<Vector6> p)
    {
      times     = std::move(t);
      positions = std::move(p);
      const std::size_t n = times.size();
      std::vector<double> h(n - 1);
      for (std::size_t i = 0; i + 1 < n; ++i)
        h[i] = times[i + 1] - times[i];
      // The tridiagonal system sub_i M_{i−1} + diag_i M_i + sup_i M_{i+1} = rhs_i, diagonally
      // dominant, by the Thomas algorithm.
      std::vector<double>  sub(n, 0.), diag(n, 0.), sup(n, 0.);
      std::vector<Vector6> M(n);
      for (std::size_t i = 0; i < n; ++i)
        {
          const Vector6 right = i + 1 < n ? Vector6((positions[i + 1] - positions[i]) / h[i]) :
                                            Vector6(Vector6::Zero());
          const Vector6 left  = i > 0 ? Vector6((positions[i] - positions[i - 1]) / h[i - 1]) :
                                        Vector6(Vector6::Zero());
          sub[i]  = i > 0 ? h[i - 1] : 0.;
          sup[i]  = i + 1 < n ? h[i] : 0.;
          diag[i] = 2. * (sub[i] + sup[i]);
          M[i]    = 6. * (right - left);
        }
      for (std::size_t i = 1; i < n; ++i)
        {
          const double w = sub[i] / diag[i - 1];
          diag[i] -= w * sup[i - 1];
          M[i] -= w * M[i - 1];
        }
      M[n - 1] /= diag[n - 1];
      for (std::size_t i = n - 1; i-- > 0;)
        M[i] = (M[i] - sup[i] * M[i + 1]) / diag[i];
      velocities.assign(n, Vector6::Zero());
      accelerations.assign(n, Vector6::Zero());
      for (std::size_t i = 1; i + 1 < n; ++i)
        {
          velocities[i]    = (positions[i + 1] - positions[i]) / h[i] - h[i] * (2. * M[i] + M[i + 1]) / 6.;
          accelerations[i] = M[i];
        }
    }

    std::string          source;
    std::vector<double>  times;
    std::vector<Vector6> positions, velocities, accelerations;
  };
} // namespace seiche
