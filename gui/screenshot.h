// Saving the rendered frame as a PNG: glReadPixels of the back buffer after the frame was drawn and
// before the swap, rows flipped (OpenGL's origin is bottom-left, images are top-down), encoded by
// stb_image_write and written atomically.
//
//   // after ImGui_ImplOpenGL3_RenderDrawData(), before glfwSwapBuffers():
//   std::string error;
//   if (!SaveFramebufferPng(width, height, "out.png", &error)) ... error ...
//
// Common mistake: reading after the swap (the back buffer is then undefined).
#ifndef SHIPFIT_GUI_SCREENSHOT_H_
#define SHIPFIT_GUI_SCREENSHOT_H_

#include <string>
#include <vector>

namespace shipfit::gui {

// Reads the current back buffer (RGB, top row first).
std::vector<unsigned char> ReadFramebuffer(int width, int height);
// Encodes RGB pixels (top row first) as PNG and writes them atomically. False with *error set when
// encoding or writing fails.
bool WritePng(const std::vector<unsigned char>& rgb, int width, int height, const std::string& path,
              std::string* error);
bool SaveFramebufferPng(int width, int height, const std::string& path, std::string* error);

}  // namespace shipfit::gui

#endif  // SHIPFIT_GUI_SCREENSHOT_H_
