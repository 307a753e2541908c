#include "gui_test_util.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <stb_image.h>  // the implementation is in libstb

#include "shipfit/core/file.h"
#include "test_utilities/test_paths.h"

namespace shipfit::gui::testing {

GuiResult RunGui(const std::string& args, const std::string& dir) {
  const std::string out = dir + "/gui_stdout.txt", err = dir + "/gui_stderr.txt";
  const char* display = std::getenv("DISPLAY");
  const std::string wrapper =
      display != nullptr && display[0] != '\0' ? "" : "xvfb-run -a -s \"-screen 0 1280x800x24\" ";
  const std::string cmd = "cd " + shipfit::testing::SourcePath("") + " && LIBGL_ALWAYS_SOFTWARE=1 " + wrapper +
                          SHIPFIT_GUI_EXECUTABLE + " " + args + " > " + out + " 2> " + err;
  const int status = std::system(cmd.c_str());
  GuiResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  return r;
}

std::string WriteText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

bool Image::Load(const std::string& path) {
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (data == nullptr) return false;
  rgb.assign(data, data + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  stbi_image_free(data);
  return true;
}

std::array<int, 3> Image::At(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

bool NearColour(const Image& image, double x, double y, const Rgb& colour, int radius, int tolerance) {
  const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = cx + dx, py = cy + dy;
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
      const Rgb c = image.At(px, py);
      if (std::abs(c[0] - colour[0]) <= tolerance && std::abs(c[1] - colour[1]) <= tolerance &&
          std::abs(c[2] - colour[2]) <= tolerance) {
        return true;
      }
    }
  }
  return false;
}

Json ReadSidecar(const std::string& png) { return Json::Parse(ReadFile(png + ".json"), png + ".json"); }

const Json* FindPlot(const Json& sidecar, const std::string& name) {
  const Json& plots = sidecar["plots"];
  for (std::size_t i = 0; i < plots.size(); ++i) {
    if (plots[i]["name"].AsString() == name) return &plots[i];
  }
  return nullptr;
}

const Json* FindSeries(const Json& plot, const std::string& prefix) {
  const Json& series = plot["series"];
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (series[i]["name"].AsString().rfind(prefix, 0) == 0) return &series[i];
  }
  return nullptr;
}

std::array<double, 2> Project(const Json& plot, double x, double y) {
  const Json& t = plot["transform"];
  return {t["scale_x"].AsNumber() * x + t["offset_x"].AsNumber(), t["scale_y"].AsNumber() * y + t["offset_y"].AsNumber()};
}

bool Inside(const Json& plot, double px, double py, double margin) {
  const Json& r = plot["rect"];
  return px >= r[0].AsNumber() + margin && py >= r[1].AsNumber() + margin && px <= r[2].AsNumber() - margin &&
         py <= r[3].AsNumber() - margin;
}

}  // namespace shipfit::gui::testing
