// Time to open a report page in headless Chromium (docs/report.md, "Time to open"): the page
// opened RUNS times in fresh tabs of one browser, each from the navigation until
// window.mowersimReport.ready resolves (every chart and the 3D view drawn); prints each run,
// the median and the extremes, the CPU the browser's processes used per run, and this
// program's peak resident memory (the browser's is not included).
//   report_open_bench PAGE.html [RUNS=5]
// The full MTR 122 page of the browser test (ctest -R ReportInBrowser) is
// build/test-out/report/browser/full/report.html.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/report/chromium.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: report_open_bench PAGE.html [RUNS]\n");
    return 2;
  }
  const fs::path page = argv[1];
  const int runs = argc > 2 ? std::stoi(argv[2]) : 5;
  if (!fs::is_regular_file(page) || runs < 1) {
    std::fprintf(stderr, "report_open_bench: %s: no such page, or RUNS < 1\n", page.c_str());
    return 2;
  }
  try {
    mowersim::test::HeadlessChromium browser(fs::temp_directory_path() / "mowersim_report_open_bench");
    std::vector<double> open_ms, cpu_ms;
    for (int i = 0; i < runs; ++i) {
      const auto v = mowersim::test::visit(browser, page, "", true);
      if (!v.errors.empty()) {
        std::fprintf(stderr, "report_open_bench: the page logged: %s\n", v.errors[0].c_str());
        return 1;
      }
      open_ms.push_back(v.open_ms);
      cpu_ms.push_back(v.cpu_ms);
      std::printf("run %d: ready %.0f ms after navigation (page's clock %.0f ms), browser CPU %.0f ms\n",
                  i + 1, v.open_ms, v.ready.value("ms", 0.0), v.cpu_ms);
    }
    std::vector<double> sorted = open_ms;
    std::sort(sorted.begin(), sorted.end());
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::printf("%s (%.1f MB): open median %.0f ms, min %.0f, max %.0f over %d runs; peak RSS %.1f MB\n",
                page.filename().c_str(), fs::file_size(page) / 1e6, sorted[sorted.size() / 2],
                sorted.front(), sorted.back(), runs, u.ru_maxrss / 1024.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report_open_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
