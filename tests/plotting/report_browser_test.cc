// The example report in a real browser: `shipfit report --study trials/mariner-study.xml` is
// rendered by headless Chromium; the screenshot must not be blank, the page must log no error
// (its inline script records script errors, failed loads and CSP violations in #console-errors),
// and every plot of the HTML must be in the rendered DOM with a non-zero size. Chromium is
// required: without it the test fails (scripts/setup.sh installs it; set SHIPFIT_CHROMIUM to use
// another binary).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>

#include "shipfit/core/file.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

namespace fs = std::filesystem;

int RunCommand(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string FindChromium() {
  if (const char* env = std::getenv("SHIPFIT_CHROMIUM")) return env;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const char* path = std::getenv("PATH");
    std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
    std::size_t start = 0;
    while (start <= dirs.size()) {
      const std::size_t end = std::min(dirs.find(':', start), dirs.size());
      const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
      if (fs::is_regular_file(candidate)) return candidate.string();
      start = end + 1;
    }
  }
  return "";
}

// Every value of `attribute` on elements whose text starts with `tag` ("<svg").
std::vector<std::string> AttributeValues(const std::string& html, const std::string& tag, const std::string& attribute) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while ((pos = html.find(tag, pos)) != std::string::npos) {
    const std::size_t end = html.find('>', pos);
    const std::string element = html.substr(pos, end - pos);
    const std::size_t a = element.find(" " + attribute + "=\"");
    if (a != std::string::npos) {
      const std::size_t v = a + attribute.size() + 3;
      out.push_back(element.substr(v, element.find('"', v) - v));
    }
    pos = end;
  }
  return out;
}

// The value of `attribute` of the element with id `id`.
std::string AttributeOf(const std::string& html, const std::string& id, const std::string& attribute) {
  const std::size_t pos = html.find("id=\"" + id + "\"");
  if (pos == std::string::npos) return "";
  const std::size_t start = html.rfind('<', pos);
  const std::size_t end = html.find('>', pos);
  const std::string element = html.substr(start, end - start);
  const std::size_t a = element.find(" " + attribute + "=\"");
  if (a == std::string::npos) return "";
  const std::size_t v = a + attribute.size() + 3;
  return element.substr(v, element.find('"', v) - v);
}

class ReportInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: CTest runs the tests of this suite as separate, possibly parallel, processes.
    dir_ = new std::string(testing::TempDir("report_browser_" + std::to_string(getpid())));
    chromium_ = new std::string(FindChromium());
    html_path_ = new std::string(*dir_ + "/report.html");
    const auto t0 = std::chrono::steady_clock::now();
    report_code_ = RunCommand("cd " + testing::SourcePath("") + " && " + testing::ShipfitExecutable() +
                       " report --study trials/mariner-study.xml --out " + *html_path_ + " > " + *dir_ +
                       "/report.out 2> " + *dir_ + "/report.err");
    report_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  static void TearDownTestSuite() {
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(*dir_);  // kept for inspection on failure
    delete dir_;
    delete chromium_;
    delete html_path_;
  }
  // Headless Chromium with networking off; `mode` is "--screenshot=FILE" or "--dump-dom".
  static int Chromium(const std::string& mode, const std::string& out, const std::string& err) {
    const std::string profile = *dir_ + "/profile" + std::to_string(++runs_);
    fs::create_directories(profile);
    return RunCommand(*chromium_ +
               " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
               " --disable-component-update --disable-sync --disable-extensions --hide-scrollbars"
               " --user-data-dir=" + profile + " --window-size=1280,4000 --virtual-time-budget=10000"
               " --enable-logging=stderr --v=0 " + mode + " file://" + *html_path_ + " > " + out + " 2> " + err);
  }
  static std::string* dir_;
  static std::string* chromium_;
  static std::string* html_path_;
  static int report_code_;
  static double report_seconds_;
  static int runs_;
};
std::string* ReportInBrowser::dir_ = nullptr;
std::string* ReportInBrowser::chromium_ = nullptr;
std::string* ReportInBrowser::html_path_ = nullptr;
int ReportInBrowser::report_code_ = -1;
double ReportInBrowser::report_seconds_ = 0;
int ReportInBrowser::runs_ = 0;

TEST_F(ReportInBrowser, ExampleStudyWritesASelfContainedReport) {
  ASSERT_EQ(report_code_, 0) << ReadFile(*dir_ + "/report.err");
#ifndef SHIPFIT_SANITIZED  // the sanitizers slow everything 2-10x: no wall-clock bound there
  EXPECT_LT(report_seconds_, 15.0);
#endif
  const std::string html = ReadFile(*html_path_);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // Nothing from the network or other files: no src/href to a URL, no @import, no url() but data:.
  for (const char* forbidden : {"src=\"http", "href=\"http", "src='http", "href=\"//", "@import", "url(http",
                                "<link ", "<img ", "<iframe"}) {
    EXPECT_EQ(html.find(forbidden), std::string::npos) << forbidden;
  }
  EXPECT_NE(html.find("Content-Security-Policy"), std::string::npos);
  // The sections and the reproducibility facts.
  for (const char* id : {"id=\"glance\"", "id=\"ship\"", "id=\"manoeuvres\"", "id=\"validation\"", "id=\"fit\"",
                         "id=\"identifiability\"", "id=\"sensitivity\"", "id=\"uncertainty\"", "id=\"reproduce\""}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }
  EXPECT_NE(html.find("report --study trials/mariner-study.xml"), std::string::npos);
  EXPECT_NE(html.find("Ceres Solver"), std::string::npos);
  EXPECT_NE(html.find("@media print"), std::string::npos);
}

TEST_F(ReportInBrowser, RendersEveryPlotWithoutErrors) {
  ASSERT_EQ(report_code_, 0) << ReadFile(*dir_ + "/report.err");
  ASSERT_FALSE(chromium_->empty()) << "Chromium not found (install the Debian package 'chromium': scripts/setup.sh "
                                      "does; or set SHIPFIT_CHROMIUM)";
  const std::string html = ReadFile(*html_path_);
  const std::vector<std::string> plots = AttributeValues(html, "<svg", "data-plot");
  const std::set<std::string> unique(plots.begin(), plots.end());
  EXPECT_EQ(unique.size(), plots.size()) << "plot ids must be unique";
  for (const char* expected : {"trajectory-turn-35", "trajectory-turn-m35", "history-turn-35", "zigzag-zigzag-10-10",
                               "zigzag-zigzag-20-20", "history-zigzag-20-20", "fit-residuals", "tornado-1-turn-35",
                               "tornado-2-zigzag-20-20", "intervals-1-turn-35", "histograms-1-turn-35",
                               "bands-1-turn-35", "tracks-1-turn-35", "histograms-2-zigzag-20-20"}) {
    EXPECT_EQ(unique.count(expected), 1u) << expected;
  }

  const std::string dom_path = *dir_ + "/dom.html", dom_err = *dir_ + "/dom.err";
  ASSERT_EQ(Chromium("--dump-dom", dom_path, dom_err), 0) << ReadFile(dom_err);
  const std::string dom = ReadFile(dom_path);
  ASSERT_FALSE(dom.empty()) << ReadFile(dom_err);
  // The page's own checks ran after load.
  EXPECT_EQ(AttributeOf(dom, "render-check", "data-status"), "done");
  EXPECT_EQ(AttributeOf(dom, "console-errors", "data-count"), "0") << dom.substr(dom.find("id=\"console-errors\""), 2000);
  EXPECT_EQ(AttributeOf(dom, "render-check", "data-plots"), std::to_string(plots.size()));
  EXPECT_EQ(AttributeOf(dom, "render-check", "data-rendered"), std::to_string(plots.size()));
  // Every plot of the file is in the DOM and has a size.
  const std::vector<std::string> dom_plots = AttributeValues(dom, "<svg", "data-plot");
  EXPECT_EQ(std::set<std::string>(dom_plots.begin(), dom_plots.end()), unique);
  const std::vector<std::string> sizes = AttributeValues(dom, "<svg", "data-rendered");
  ASSERT_EQ(sizes.size(), plots.size());
  for (const std::string& s : sizes) {
    const std::size_t x = s.find('x');
    ASSERT_NE(x, std::string::npos) << s;
    EXPECT_GT(std::stoi(s.substr(0, x)), 300) << s;
    EXPECT_GT(std::stoi(s.substr(x + 1)), 200) << s;
  }
  // No console message from the page (Chromium logs them as CONSOLE lines).
  const std::string log = ReadFile(dom_err);
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
  EXPECT_EQ(log.find(":CONSOLE"), std::string::npos) << log;
  EXPECT_EQ(log.find("Refused to"), std::string::npos) << log;
}

TEST_F(ReportInBrowser, ScreenshotIsNotBlank) {
  ASSERT_EQ(report_code_, 0) << ReadFile(*dir_ + "/report.err");
  ASSERT_FALSE(chromium_->empty()) << "Chromium not found (install the Debian package 'chromium': scripts/setup.sh "
                                      "does; or set SHIPFIT_CHROMIUM)";
  const std::string png = *dir_ + "/screenshot.png", err = *dir_ + "/screenshot.err";
  ASSERT_EQ(Chromium("--screenshot=" + png, *dir_ + "/screenshot.out", err), 0) << ReadFile(err);
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load(png.c_str(), &w, &h, &n, 3);
  ASSERT_NE(pixels, nullptr) << "not a PNG: " << png << "\n" << ReadFile(err);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 4000);
  // Not blank: many colours, a good share of ink, and the badges' Okabe-Ito colours.
  std::map<unsigned, long> histogram;
  long ink = 0;
  for (long i = 0; i < static_cast<long>(w) * h; ++i) {
    const unsigned char* p = pixels + 3 * i;
    const unsigned rgb = (p[0] << 16) | (p[1] << 8) | p[2];
    ++histogram[rgb];
    if (p[0] < 160 && p[1] < 160 && p[2] < 160) ++ink;
  }
  stbi_image_free(pixels);
  EXPECT_GT(histogram.size(), 100u) << "distinct colours";
  const double ink_share = static_cast<double>(ink) / (static_cast<double>(w) * h);
  EXPECT_GT(ink_share, 0.01) << "dark pixels (text, lines)";
  long most = 0;
  for (const auto& [rgb, count] : histogram) most = std::max(most, count);
  EXPECT_LT(most, static_cast<long>(0.9 * w * h)) << "one colour fills the page";
  EXPECT_GT(histogram[0x009E73], 200) << "bluish-green 'pass' badges";
  EXPECT_GT(histogram[0xD55E00], 200) << "vermillion 'fail' badges";
  EXPECT_GT(histogram[0xFFFFFF], static_cast<long>(0.2 * w * h)) << "the white page";
}

}  // namespace
}  // namespace shipfit
