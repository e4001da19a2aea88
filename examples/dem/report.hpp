#pragma once
// What the driver reports while it runs: the history rows and their CSV files (history.csv,
// compaction.csv), the status lines on stderr, the late slopes that judge the steady state, and
// states.csv (the engine's view of the measured states). The tables are table.hpp's.
#include "measure.hpp"
#include "snapshot.hpp"

#include <chrono>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace dem {

/// One row of history.csv (and compaction.csv).
struct HistoryRow {
  std::int64_t step = 0;
  double strain = 0, q_over_p0 = 0, p_over_p0 = 0, vol_strain = 0, void_ratio = 0;
  std::int64_t contacts = 0;
  double force_imbalance = 0;
};

/// Appends one history row to a CSV stream.
inline void append_history_row(std::ostream& f, const HistoryRow& r) {
  f << r.step << ',' << std::setprecision(9) << r.strain << ',' << r.q_over_p0 << ','
    << r.p_over_p0 << ',' << r.vol_strain << ',' << r.void_ratio << ',' << r.contacts << ','
    << std::setprecision(4) << r.force_imbalance << '\n';
}

/// Writes history rows to `path` (header first, replacing the file).
inline void write_history_csv(const std::string& path, const std::vector<HistoryRow>& rows) {
  std::ofstream f(path, std::ios::trunc);
  f << "step,strain,q_over_p0,p_over_p0,vol_strain,void_ratio,contacts,force_imbalance\n";
  for (const auto& r : rows) append_history_row(f, r);
}

/// Linear-regression slope of y against the strain over the rows with strain <= from (the late
/// part of a compression); 0 with fewer than 3 rows.
inline double late_slope(const std::vector<HistoryRow>& h, double from, double HistoryRow::*y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (const auto& r : h)
    if (r.strain <= from) {
      sx += r.strain; sy += r.*y; sxx += r.strain * r.strain; sxy += r.strain * (r.*y); m += 1;
    }
  if (m < 3) return 0;
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

/// What a status line shows.
struct Progress {
  int dim = 0;
  bool compaction = true;  ///< else loading
  std::int64_t step = 0;
  double p_over_p0 = 0, void_ratio = 0;  ///< shown during the compaction
  double strain = 0, q_over_p0 = 0;      ///< shown during the loading
  double coordination = 0;               ///< z = 2M/N
  double imbalance = 0;
  std::int64_t steps_left = 0;  ///< of the loading, for the ETA
};

/// Status lines on stderr, with the steps per second since the previous line.
class StatusLine {
 public:
  using Clock = std::chrono::steady_clock;
  /// True if `every` seconds have passed since the last line.
  bool due(double every) const { return seconds_since_last() >= every; }
  /// Prints the line for `p`.
  void print(const Progress& p) {
    const auto now = Clock::now();
    const double el = std::chrono::duration<double>(now - last_).count();
    const double sps = el > 0 ? static_cast<double>(p.step - step_last_) / el : 0;
    std::ostringstream s;
    s << "[" << p.dim << "D " << (p.compaction ? "compact" : "load") << "] step " << p.step;
    if (p.compaction)
      s << " p/p0 " << std::setprecision(4) << p.p_over_p0 << " e " << std::setprecision(4)
        << p.void_ratio;
    else
      s << " strain " << std::fixed << std::setprecision(4) << p.strain << " q/p0 "
        << std::setprecision(3) << p.q_over_p0 << " p/p0 " << p.p_over_p0 << std::defaultfloat;
    s << " z " << std::setprecision(3) << p.coordination << " imb " << std::setprecision(2)
      << p.imbalance << " | " << static_cast<long long>(sps) << " steps/s";
    if (!p.compaction && sps > 0)
      s << " ETA " << static_cast<long long>(static_cast<double>(p.steps_left) / sps) << " s";
    std::cerr << s.str() << std::endl;
    last_ = now;
    step_last_ = p.step;
  }

 private:
  double seconds_since_last() const {
    return std::chrono::duration<double>(Clock::now() - last_).count();
  }
  Clock::time_point last_ = Clock::now();
  std::int64_t step_last_ = 0;
};

/// Header of states.csv.
inline constexpr const char* kStatesCsvHeader =
    "label,step,strain,d_eps,q_over_p0,void_ratio,contacts,effective_particles,"
    "coordination_2M_over_N,effective_coordination_2M_over_Nbar,mean_diameter,"
    "q_slope_late,vol_slope_late\n";

/// One line of states.csv (without the newline): a measured state, its fabric and the late
/// slopes of q/p0 and vol_strain.
template <int Dim>
std::string states_csv_line(const StateIncrement<Dim>& s, std::int64_t step, const Fabric& c,
                            double q_slope, double vol_slope) {
  std::ostringstream line;
  line << s.label << ',' << step << ',' << std::setprecision(6) << s.strain << ',' << s.d_eps
       << ',' << s.q_over_p0 << ',' << s.void_ratio << ',' << c.contacts << ','
       << c.effective_particles << ',' << c.coordination << ',' << c.effective_coordination
       << ',' << s.mean_diameter << ',' << q_slope << ',' << vol_slope;
  return line.str();
}

}  // namespace dem
