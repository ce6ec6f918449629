#pragma once
// Time-history plots drawn off-screen with VTK's charts: one panel per quantity, stacked
// vertically in one picture, each run a line of its own colour with a legend. Uses the same
// off-screen contexts as the Renderer (egl, osmesa, glx).

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "seaway/render/image.h"
#include "seaway/render/renderer.h"

namespace seaway::render {

// One line of a panel: values y at times t (same length).
struct PlotSeries {
  std::string label;
  std::vector<double> t;
  std::vector<double> y;
};

// One panel: its vertical-axis title ("roll (deg)") and its lines.
struct PlotPanel {
  std::string yTitle;
  std::vector<PlotSeries> series;
};

struct PlotOptions {
  int width = 1280;
  int height = 960;
  Backend backend = Backend::kAuto;
  std::string title;
  std::string xTitle = "time (s)";
  // Points marked on the lines (a sweep's grid points).
  bool markers = false;
};

// "roll_deg" -> "roll (deg)", "u_m_s" -> "u (m/s)", "time_s" -> "time (s)"; a name without a
// known unit suffix is returned with underscores as spaces.
std::string axisTitleFromColumn(const std::string& column);

// Each series is drawn in its own colour and, past the palette, its own dash pattern; the
// legend stands right of the axes (outside the data); a constant series gets a vertical
// range of +-1 (or +-10 %) about its value.
// Draws the panels and reads the picture back. Throws InputError if there are no panels, a
// series is empty or its t and y differ in length, or the size is not positive or above
// 16384; BackendError if the backend cannot be used.
Image plotTimeHistories(const std::vector<PlotPanel>& panels, const PlotOptions& options = {});

// The same written as a PNG. Throws seaway::Error if the file cannot be written.
void plotToPng(const std::vector<PlotPanel>& panels, const std::string& path,
               const PlotOptions& options = {});

// A polar diagram of a value over speed and heading (a limiting significant wave height):
// speed radial, one ring per speed from the centre out, heading angular (0 deg at the bottom,
// 90 deg to the right, 180 deg, head seas in the case's convention, at the top); each
// (speed, heading) a sector coloured by its value. Headings all within 0-180 deg are also
// drawn mirrored on the left (a ship symmetric port and starboard).
struct PolarPanel {
  std::string title;
  std::vector<double> speeds;  // ring labels, in speedUnit
  std::string speedUnit = "kn";
  std::vector<double> headingsDeg;          // increasing
  std::vector<std::vector<double>> values;  // [speed][heading]; inf drawn at the scale's top,
                                            // NaN left blank
};

struct PolarOptions {
  int width = 1600;
  int height = 800;
  Backend backend = Backend::kAuto;
  std::string title;
  std::string scalarTitle = "limiting Hs (m)";
  double max = 0.0;  // the top of the colour scale; 0: from the largest finite value
};

// The layout every polar drawing shares (this one and the studio's): each heading's sector
// (deg) halfway to its neighbours, the ends half a step out, kept within 0-180 when all
// headings are; and whether the headings are drawn mirrored to port (all within 0-180).
std::vector<std::pair<double, double>> polarSectorBounds(const std::vector<double>& headingsDeg);
bool polarMirrored(const std::vector<double>& headingsDeg);
// The viridis colour (RGB in 0..1) at t in 0..1, the pictures' colour scale.
std::array<double, 3> viridisColour(double t);

// The panels side by side with one colour bar. Throws InputError for no panels, a panel
// whose values do not match its speeds and headings, headings not increasing, or a bad size;
// BackendError if the backend cannot be used.
Image plotPolar(const std::vector<PolarPanel>& panels, const PolarOptions& options = {});
void polarToPng(const std::vector<PolarPanel>& panels, const std::string& path,
                const PolarOptions& options = {});

}  // namespace seaway::render
