#include "screenshot.h"

#include <cstring>
#include <exception>

#include <GL/gl.h>
#include <stb_image_write.h>  // the implementation is in libstb

#include "shipfit/core/file.h"

namespace shipfit::gui {

namespace {

void AppendToString(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::vector<unsigned char> ReadFramebuffer(int width, int height) {
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  std::vector<unsigned char> bottom_up(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  std::vector<unsigned char> top_down(bottom_up.size());
  for (int y = 0; y < height; ++y) {
    std::memcpy(&top_down[static_cast<std::size_t>(y) * row],
                &bottom_up[static_cast<std::size_t>(height - 1 - y) * row], row);
  }
  return top_down;
}

bool WritePng(const std::vector<unsigned char>& rgb, int width, int height, const std::string& path,
              std::string* error) {
  std::string png;
  if (stbi_write_png_to_func(AppendToString, &png, width, height, 3, rgb.data(), width * 3) == 0) {
    *error = "PNG encoding failed";
    return false;
  }
  try {
    WriteFileAtomically(path, png);
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}

bool SaveFramebufferPng(int width, int height, const std::string& path, std::string* error) {
  if (width <= 0 || height <= 0) {
    *error = "the window has no area";
    return false;
  }
  while (glGetError() != GL_NO_ERROR) {
  }  // errors of earlier calls are not ours
  const std::vector<unsigned char> rgb = ReadFramebuffer(width, height);
  if (glGetError() != GL_NO_ERROR) {
    *error = "glReadPixels failed";
    return false;
  }
  return WritePng(rgb, width, height, path, error);
}

}  // namespace shipfit::gui
