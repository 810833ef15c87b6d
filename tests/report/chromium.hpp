// Headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe: the
// browser reads commands from fd 3 and writes replies and events to fd 4, each a JSON text
// ended by '\0'). Used by the report's browser test to open a page, collect its console
// errors, exceptions and network requests, evaluate checks in it and take a screenshot.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mowersim::test {

class HeadlessChromium {
 public:
  // Starts `chromium` (from PATH, or $MOWERSIM_CHROMIUM) headless, as root too (--no-sandbox),
  // without GPU (WebGL on SwiftShader), with every host name resolving to nothing and every
  // connection sent to a refusing proxy: nothing it is asked to fetch can leave the machine.
  // The profile and the browser's log go to `work_dir`. Throws std::runtime_error when it
  // cannot be started.
  explicit HeadlessChromium(const std::filesystem::path& work_dir);
  ~HeadlessChromium();
  HeadlessChromium(const HeadlessChromium&) = delete;
  HeadlessChromium& operator=(const HeadlessChromium&) = delete;

  // Sends a command (to the browser, or to a page's session) and returns its result; events
  // that arrive meanwhile are kept in events(). Throws std::runtime_error for a protocol
  // error reply, a browser that exits, or no reply within timeout_s.
  nlohmann::json call(const std::string& method,
                      const nlohmann::json& params = nlohmann::json::object(),
                      const std::string& session = "", double timeout_s = 30.0);
  // Waits until an event `method` of `session` arrives (or has arrived since the last wait).
  nlohmann::json wait_for_event(const std::string& method, const std::string& session,
                                double timeout_s = 30.0);
  const std::vector<nlohmann::json>& events() const { return events_; }
  const std::filesystem::path& log_file() const { return log_; }
  // CPU time (user + system, s) used so far by the browser's processes that are alive.
  double cpu_seconds() const;

 private:
  nlohmann::json read_message(double timeout_s);
  pid_t pid_ = -1;
  int to_browser_ = -1, from_browser_ = -1;
  int next_id_ = 1;
  std::string buffer_;
  std::vector<nlohmann::json> events_;
  std::size_t waited_ = 0;
  std::filesystem::path log_;
};

// One page opened in a new tab: what it logged, what it asked for, how long it took and what
// it showed.
struct PageVisit {
  double open_ms = 0;     // from the navigation to window.mowersimReport.ready resolved
  nlohmann::json ready;   // what the ready promise resolved with (or null without one)
  nlohmann::json checks;  // the result of the `checks` expression
  // CPU time (user + system) of every process of the browser from the navigation to ready:
  // what opening the page costs, which a machine loaded by other work does not inflate.
  double cpu_ms = 0;
  std::vector<std::string> errors;            // console errors, exceptions, error log entries
  std::vector<std::string> requests;          // every URL the page requested
  std::vector<std::string> requests_outside;  // those not file:, data:, blob: or about:
  std::string png;                            // screenshot of the whole page (PNG bytes)
};

// Opens file://`html` at the given viewport, waits for the load event and (when `wait_ready`)
// for window.mowersimReport.ready, evaluates `checks` (a JavaScript expression, returned by
// value; promises awaited) and screenshots the page. Throws std::runtime_error on protocol
// failures.
PageVisit visit(HeadlessChromium& browser, const std::filesystem::path& html,
                const std::string& checks, bool wait_ready, int width = 1400, int height = 1000);

// Luminance statistics of a PNG: mean and variance of 0.299 R + 0.587 G + 0.114 B (0..255)
// over all pixels. Throws std::runtime_error for data libpng cannot read.
struct PixelStats {
  int width = 0, height = 0;
  double mean = 0, variance = 0;
};
PixelStats png_pixel_stats(const std::string& png);

}  // namespace mowersim::test
