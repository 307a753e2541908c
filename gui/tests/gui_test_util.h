// Helpers of the GUI tests: run shipfit-gui in scenario mode, read its screenshot and sidecar,
// look for colours near projected points.
#ifndef SHIPFIT_GUI_TESTS_GUI_TEST_UTIL_H_
#define SHIPFIT_GUI_TESTS_GUI_TEST_UTIL_H_

#include <array>
#include <string>
#include <vector>

#include "shipfit/core/json.h"

namespace shipfit::gui::testing {

struct GuiResult {
  int code = -1;
  std::string out;
  std::string err;
};

// Runs `shipfit-gui ARGS` in the source directory (so scenario paths like coefficients/mariner.xml
// resolve), under xvfb-run when there is no DISPLAY.
GuiResult RunGui(const std::string& args, const std::string& dir);

// Writes `text` to dir/name and returns the path.
std::string WriteText(const std::string& dir, const std::string& name, const std::string& text);

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  bool Load(const std::string& path);
  std::array<int, 3> At(int x, int y) const;
};

using Rgb = std::array<int, 3>;

// Whether a pixel within `radius` pixels (a square) of (x, y) has every channel within `tolerance`
// of `colour`. (x, y) are ImGui coordinates: pixel (floor(x), floor(y)).
bool NearColour(const Image& image, double x, double y, const Rgb& colour, int radius, int tolerance);

// The sidecar of a screenshot (OUT.png.json).
Json ReadSidecar(const std::string& png);
// The plot `name` of a sidecar, or null.
const Json* FindPlot(const Json& sidecar, const std::string& name);
// The first series of `plot` whose name starts with `prefix`, or null.
const Json* FindSeries(const Json& plot, const std::string& prefix);

// Pixel of the world point (x, y) through a sidecar plot's transform.
std::array<double, 2> Project(const Json& plot, double x, double y);
// Whether (px, py) lies inside the plot's data rectangle, `margin` pixels in.
bool Inside(const Json& plot, double px, double py, double margin);

}  // namespace shipfit::gui::testing

#endif  // SHIPFIT_GUI_TESTS_GUI_TEST_UTIL_H_
