#pragma once

#include <string>
#include <vector>

// align-eval's figures (paper Figs. 9 and 12) drawn with QCustomPlot on Qt's offscreen
// platform, each written as NAME.png and NAME.svg. Qt-free interface: only
// rivage-cli-align-eval links Qt.
namespace rivage::cli {

struct OffsetSeries {
  std::string method;
  std::vector<double> a_t;       // seconds along survey A
  std::vector<double> offset_s;  // chosen minus reference frame of B, seconds
};

// Fig. 9: dir/offsets.{png,svg} (offset along the survey per method) and
// dir/distribution.{png,svg} (box plot of the absolute offset per method: quartiles,
// whiskers at the 5th/95th percentiles, the median line and the mean as a diamond).
void WriteOffsetPlots(const std::string& dir, const std::vector<OffsetSeries>& series,
                      const std::string& title);

struct WeeksSeries {
  std::string method;
  std::vector<double> weeks;   // weeks between the surveys
  std::vector<double> values;  // median absolute offset, seconds
};

// Figs. 10-12: dir/weeks.{png,svg}, the median absolute offset per method against weeks apart.
void WriteWeeksPlot(const std::string& dir, const std::vector<WeeksSeries>& series,
                    const std::string& title);

}  // namespace rivage::cli
