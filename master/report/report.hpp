// The report: one self-contained HTML page drawn from the result folders of `mowersim modes`,
// `mowersim frf` and `mowersim diagnose` (docs/report.md), with the same data as JSON beside it.
// The page carries three.js (the 3D view) and Chart.js (the plots) from Debian's libjs-three and
// libjs-chart.js, embedded in the program at build time, so it opens from disk with no network.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mowersim::report {

struct ReportOptions {
  // A modal table `mode,<a>_hz,...` (the paper's Table 2: vehicles/mtr122/table2.csv) to set
  // against our modes. Empty: the table that a modes folder's summary.txt was compared with,
  // when that file can still be read.
  std::filesystem::path reference;
  std::string title;  // empty: from the systems and sources shown
  // The content of the first input's modes.json, when the caller has it in memory (the modes
  // command, which has just written it): used instead of reading and parsing the file again.
  const nlohmann::json* first_modes_json = nullptr;
};

// What the page draws, as the JSON written next to it (docs/report.md gives the schema). Each
// input is a result folder or a single file:
//   modes folder  modes.json (nodes, probes, shapes; joints and component kinds from the .ssd it
//                 names, when that can be read), else modes.csv; summary.txt; mac.csv
//   frf folder    frf.csv (columns <probe>_re/_im or _mag_db/_phase_deg, optional _coherence),
//                 else frf.uff (UFF 58)
//   diagnose      diagnosis.json (every field optional)
//   a file        modes.json, diagnosis.json, *.csv (FRF table), *.uff / *.unv (UFF 58)
// Two or more modes sets on common nodes also get their MAC matrix. Throws std::runtime_error
// naming the path (and the line or field) for a missing input, an input that holds none of the
// files above, or a malformed file; nothing is written then.
nlohmann::json collect_report_data(const std::vector<std::filesystem::path>& inputs,
                                   const ReportOptions& options = {});

// The page for `data` (collect_report_data's result): HTML with the libraries, the glue script
// and the data inlined. No element of it refers to anything outside the file.
std::string render_report_html(const nlohmann::json& data);

// collect_report_data, then `out_html` and `<stem>.json` beside it (report.html ->
// report.json), each written atomically (master/io/atomic_file.hpp). Throws like
// collect_report_data, or std::runtime_error naming the output path when it cannot be written.
void write_report(const std::vector<std::filesystem::path>& dirs,
                  const std::filesystem::path& out_html, const ReportOptions& options);
void write_report(const std::vector<std::filesystem::path>& dirs,
                  const std::filesystem::path& out_html);

}  // namespace mowersim::report
