#include "tests/report/chromium.hpp"

#include <fcntl.h>
#include <png.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace mowersim::test {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string base64_decode(const std::string& in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (char c : in) {
    const int v = value(c);
    if (v < 0) continue;  // '=' padding, line breaks
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<char>((bits >> count) & 0xff));
    }
  }
  return out;
}

}  // namespace

HeadlessChromium::HeadlessChromium(const fs::path& work_dir) {
  fs::create_directories(work_dir);
  log_ = work_dir / "chromium.log";
  int to[2], from[2];
  if (pipe(to) != 0 || pipe(from) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const char* env = std::getenv("MOWERSIM_CHROMIUM");
  const std::string exe = env && *env ? env : "chromium";
  const std::string profile = "--user-data-dir=" + (work_dir / "profile").string();
  std::vector<std::string> args = {exe,
                                   "--headless=new",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--enable-unsafe-swiftshader",  // WebGL on the CPU
                                   "--remote-debugging-pipe",
                                   profile,
                                   "--no-first-run",
                                   "--no-default-browser-check",
                                   "--disable-background-networking",
                                   "--disable-component-update",
                                   "--disable-sync",
                                   "--disable-extensions",
                                   "--host-resolver-rules=MAP * ~NOTFOUND",
                                   "--proxy-server=127.0.0.1:9",  // discard port: refused
                                   "--allow-file-access-from-files",
                                   "about:blank"};
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    const int log = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log >= 0) dup2(log, 1), dup2(log, 2);
    // fds 3 and 4 as the protocol asks; move the pipe ends above them first.
    const int in = fcntl(to[0], F_DUPFD, 10), out = fcntl(from[1], F_DUPFD, 10);
    dup2(in, 3);
    dup2(out, 4);
    for (int fd = 5; fd < 1024; ++fd) close(fd);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  close(to[0]);
  close(from[1]);
  to_browser_ = to[1];
  from_browser_ = from[0];
  signal(SIGPIPE, SIG_IGN);
  call("Browser.getVersion", json::object(), "", 60.0);  // started and answering
}

HeadlessChromium::~HeadlessChromium() {
  if (pid_ > 0) {
    try {
      call("Browser.close", json::object(), "", 5.0);
    } catch (const std::exception&) {
    }
    for (int i = 0; i < 50; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  if (to_browser_ >= 0) close(to_browser_);
  if (from_browser_ >= 0) close(from_browser_);
}

double HeadlessChromium::cpu_seconds() const {
  // /proc/<pid>/stat: field 4 is the parent, 14 and 15 user and system time in clock ticks
  // (after the command name in parentheses, which may hold spaces).
  std::map<int, std::pair<int, double>> procs;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string text;
    if (!std::getline(in, text)) continue;
    const auto close = text.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(text.substr(close + 2));
    std::string state;
    int ppid = 0;
    long long skip = 0, utime = 0, stime = 0;
    rest >> state >> ppid;
    for (int f = 5; f <= 13; ++f) rest >> skip;
    rest >> utime >> stime;
    procs[std::stoi(name)] = {ppid, static_cast<double>(utime + stime) / sysconf(_SC_CLK_TCK)};
  }
  double total = 0;
  for (const auto& [pid, info] : procs) {
    for (int p = pid; p > 1 && procs.count(p); p = procs[p].first) {
      if (p == pid_) {
        total += info.second;
        break;
      }
    }
  }
  return total;
}

json HeadlessChromium::read_message(double timeout_s) {
  const auto start = Clock::now();
  for (;;) {
    const auto end = buffer_.find('\0');
    if (end != std::string::npos) {
      const std::string text = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return json::parse(text);
    }
    const double left = timeout_s - seconds_since(start);
    if (left <= 0)
      throw std::runtime_error("chromium: no message within " + std::to_string(timeout_s) +
                               " s (log: " + log_.string() + ")");
    pollfd p{from_browser_, POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(left * 1000) + 1);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    char chunk[65536];
    const ssize_t n = read(from_browser_, chunk, sizeof chunk);
    if (n <= 0) throw std::runtime_error("chromium exited (log: " + log_.string() + ")");
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

json HeadlessChromium::call(const std::string& method, const json& params,
                            const std::string& session, double timeout_s) {
  const int id = next_id_++;
  json m = {{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) m["sessionId"] = session;
  const std::string text = m.dump() + std::string(1, '\0');
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = write(to_browser_, text.data() + done, text.size() - done);
    if (n <= 0)
      throw std::runtime_error("chromium: cannot send " + method + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  const auto start = Clock::now();
  for (;;) {
    json r = read_message(timeout_s - seconds_since(start));
    if (r.contains("id") && r["id"] == id) {
      if (r.contains("error"))
        throw std::runtime_error("chromium: " + method + ": " + r["error"].dump());
      return r.value("result", json::object());
    }
    if (r.contains("method")) events_.push_back(std::move(r));
  }
}

json HeadlessChromium::wait_for_event(const std::string& method, const std::string& session,
                                      double timeout_s) {
  const auto start = Clock::now();
  for (;;) {
    for (; waited_ < events_.size(); ++waited_) {
      const json& e = events_[waited_];
      if (e["method"] == method && e.value("sessionId", "") == session) return events_[waited_++];
    }
    json r = read_message(timeout_s - seconds_since(start));
    if (r.contains("method")) events_.push_back(std::move(r));
  }
}

PageVisit visit(HeadlessChromium& browser, const fs::path& html, const std::string& checks,
                bool wait_ready, int width, int height) {
  PageVisit v;
  const std::string target =
      browser.call("Target.createTarget", {{"url", "about:blank"}})["targetId"];
  const std::string session =
      browser.call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}})["sessionId"];
  const std::size_t first_event = browser.events().size();
  for (const char* domain : {"Runtime.enable", "Log.enable", "Network.enable", "Page.enable"})
    browser.call(domain, json::object(), session);
  browser.call("Emulation.setDeviceMetricsOverride",
               {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}},
               session);
  const std::string url = "file://" + fs::absolute(html).lexically_normal().string();
  const double cpu_before = browser.cpu_seconds();
  const auto start = Clock::now();
  browser.call("Page.navigate", {{"url", url}}, session);
  browser.wait_for_event("Page.loadEventFired", session, 60.0);
  if (wait_ready) {
    const json r = browser.call("Runtime.evaluate",
                                {{"expression", "window.mowersimReport.ready"},
                                 {"awaitPromise", true},
                                 {"returnByValue", true}},
                                session, 60.0);
    v.open_ms = 1000.0 * seconds_since(start);
    v.cpu_ms = 1000.0 * (browser.cpu_seconds() - cpu_before);
    if (r.contains("exceptionDetails"))
      v.errors.push_back("ready: " + r["exceptionDetails"].dump());
    v.ready = r["result"].value("value", json());
  } else {
    v.open_ms = 1000.0 * seconds_since(start);
  }
  if (!checks.empty()) {
    const json r = browser.call(
        "Runtime.evaluate",
        {{"expression", checks}, {"awaitPromise", true}, {"returnByValue", true}}, session, 60.0);
    if (r.contains("exceptionDetails"))
      v.errors.push_back("checks: " + r["exceptionDetails"].dump());
    v.checks = r["result"].value("value", json());
  }
  const json metrics = browser.call("Page.getLayoutMetrics", json::object(), session);
  const json size =
      metrics.contains("cssContentSize") ? metrics["cssContentSize"] : metrics["contentSize"];
  const double w = std::max(1.0, size.value("width", 1.0 * width)),
               h = std::min(8000.0, std::max(1.0, size.value("height", 1.0 * height)));
  const json shot =
      browser.call("Page.captureScreenshot",
                   {{"format", "png"},
                    {"captureBeyondViewport", true},
                    {"clip", {{"x", 0}, {"y", 0}, {"width", w}, {"height", h}, {"scale", 1}}}},
                   session, 60.0);
  v.png = base64_decode(shot["data"]);
  // A last round trip so that every event the page sent before it is in.
  browser.call("Runtime.evaluate", {{"expression", "1"}}, session);
  const auto& events = browser.events();
  for (std::size_t i = first_event; i < events.size(); ++i) {
    const json& e = events[i];
    if (e.value("sessionId", "") != session) continue;
    const std::string m = e["method"];
    const json& p = e["params"];
    if (m == "Runtime.consoleAPICalled" && (p["type"] == "error" || p["type"] == "assert")) {
      std::string text = "console." + p["type"].get<std::string>() + ":";
      for (const auto& a : p["args"]) {
        text += ' ';
        text += a.contains("value") ? a["value"].dump() : a.value("description", "");
      }
      v.errors.push_back(text);
    } else if (m == "Runtime.exceptionThrown") {
      const auto& d = p["exceptionDetails"];
      v.errors.push_back("exception: " + d.value("text", "") + " " +
                         (d.contains("exception") ? d["exception"].value("description", "") : ""));
    } else if (m == "Log.entryAdded" && p["entry"]["level"] == "error") {
      v.errors.push_back("log: " + p["entry"].value("text", "") + " " +
                         p["entry"].value("url", ""));
    } else if (m == "Network.requestWillBeSent") {
      const std::string u = p["request"]["url"];
      v.requests.push_back(u);
      bool inside = false;
      for (const char* scheme : {"file:", "data:", "blob:", "about:"})
        inside = inside || u.rfind(scheme, 0) == 0;
      if (!inside) v.requests_outside.push_back(u);
    }
  }
  browser.call("Target.closeTarget", {{"targetId", target}});
  return v;
}

PixelStats png_pixel_stats(const std::string& png) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, png.data(), png.size())) {
    throw std::runtime_error(std::string("screenshot is not a PNG libpng reads: ") + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("screenshot cannot be decoded: ") + image.message);
  }
  PixelStats s;
  s.width = static_cast<int>(image.width);
  s.height = static_cast<int>(image.height);
  const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = 0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2];
    sum += y;
    sum2 += y * y;
  }
  s.mean = sum / n;
  s.variance = sum2 / n - s.mean * s.mean;
  return s;
}

}  // namespace mowersim::test
