// Progress of a time-stepping run on a terminal: simulated time, step, time step, ETA; and a
// timing summary at the end. Off a terminal it prints a line every few seconds instead of
// redrawing one.
#pragma once

#include <chrono>
#include <map>
#include <string>

namespace seiche::io
{
  class ProgressDisplay
  {
  public:
    ProgressDisplay(std::string label, double t_start, double t_end);

    /// Report the state after a step; cheap when called every step (it redraws at most ~5 Hz).
    void update(double time, unsigned long step, double time_step);

    /// Finish the line and print the wall time and the time per step.
    void finish(double time, unsigned long step);

  private:
    std::string                           label;
    double                                t_start, t_end;
    bool                                  is_terminal;
    std::chrono::steady_clock::time_point wall_start, last_draw;
  };

  /// Accumulates named wall-clock sections (for code outside deal.II's TimerOutput).
  class SectionTimer
  {
  public:
    class Scope
    {
    public:
      Scope(SectionTimer &timer, const std::string &name);
      ~Scope();

    private:
      SectionTimer                         &timer;
      std::string                           name;
      std::chrono::steady_clock::time_point start;
    };

    void        add(const std::string &name, double seconds) { sections[name] += seconds; }
    double      seconds(const std::string &name) const;
    double      total() const;
    std::string table() const;
    const std::map<std::string, double> &all() const { return sections; }

  private:
    std::map<std::string, double> sections;
  };
} // namespace seiche::io
