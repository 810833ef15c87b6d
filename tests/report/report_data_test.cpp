// The report's data (master/report/report.hpp) from small result folders the tests write:
// FRF magnitudes and phases against their closed forms, the reference table's errors, the MAC
// of two modes sets, the diagnosis passed through, and inputs that are refused with their name.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <tuple>

#include "master/report/report.hpp"

namespace mowersim::report::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kOut = fs::path(MOWERSIM_TEST_OUT) / "data";

fs::path fresh(const std::string& name) {
  const fs::path d = kOut / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// A modes.json as `mowersim modes` writes it, for three nodes on a line and the given modes
// (frequency, name, translations of the three nodes as complex [ux, uy, uz] each; rotations 0).
json modes_file(
    const std::vector<std::tuple<double, std::string, std::vector<std::complex<double>>>>& modes) {
  json j = {{"format", "mowersim-modes"}, {"format_version", 1}, {"system", ""}, {"fmax_hz", 50.0}};
  for (int k = 0; k < 3; ++k) {
    j["nodes"].push_back({{"id", "rail.n" + std::to_string(k)},
                          {"component", "rail"},
                          {"port", "n" + std::to_string(k)},
                          {"position_m", {0.5 * k, 0.0, 0.3}}});
  }
  j["probes"] = json::array({{{"name", "P1"}, {"node", "rail.n2"}, {"direction", {0, 0, 1}}}});
  int index = 0;
  for (const auto& [f, name, t] : modes) {
    json re = json::array(), im = json::array();
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 6; ++c) {
        const std::complex<double> v = c < 3 ? t[3 * k + c] : 0.0;
        re.push_back(v.real()), im.push_back(v.imag());
      }
    }
    j["modes"].push_back({{"index", ++index},
                          {"name", name},
                          {"frequency_hz", f},
                          {"damping_ratio", 0.02},
                          {"clarity", 1.0},
                          {"node_shape", {{"re", re}, {"im", im}}}});
  }
  return j;
}

TEST(ReportData, FrfMagnitudeIsTwentyLogOfTheModulusAndPhaseItsArgument) {
  const fs::path d = fresh("frf");
  // H = 3 + 4i: |H| = 5, 20 log10 5 = 13.9794 dB, arg = atan2(4, 3) = 53.1301 deg; H = -1 - 0i at
  // the second line: 0 dB, phase +-180 deg.
  write(d / "frf.csv", "frequency_hz,P1_re,P1_im,P1_mag_db,P1_phase_deg\n1,3,4,0,0\n2,-1,0,0,0\n");
  const json r = collect_report_data({d});
  ASSERT_EQ(r["frf"].size(), 1u);
  const json& c = r["frf"][0]["curves"][0];
  EXPECT_EQ(c["name"], "P1");
  // From _re and _im (the mag/phase columns hold 0 on purpose: they are not read then). The
  // tolerance is double rounding of log10 and atan2.
  EXPECT_NEAR(c["magnitude_db"][0].get<double>(), 20.0 * std::log10(5.0), 1e-12);
  EXPECT_NEAR(c["phase_deg"][0].get<double>(), std::atan2(4.0, 3.0) * 180.0 / std::numbers::pi,
              1e-12);
  EXPECT_NEAR(c["magnitude_db"][1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(c["phase_deg"][1].get<double>()), 180.0, 1e-12);
  EXPECT_EQ(r["frf"][0]["frequency_hz"], json::array({1.0, 2.0}));
}

TEST(ReportData, MeasuredFrfWithMagnitudePhaseAndCoherenceColumnsIsTakenAsGiven) {
  const fs::path d = fresh("measured");
  write(d / "frf.csv",
        "frequency_hz,P2_mag_db,P2_phase_deg,P2_coherence\n5,-12.5,30,0.97\n6,-11,45,0.5\n");
  const json c = collect_report_data({d})["frf"][0]["curves"][0];
  EXPECT_EQ(c["magnitude_db"], json::array({-12.5, -11.0}));
  EXPECT_EQ(c["phase_deg"], json::array({30.0, 45.0}));
  EXPECT_EQ(c["coherence"], json::array({0.97, 0.5}));
}

TEST(ReportData, ReferenceErrorsAreOursMinusTheColumnOverTheColumn) {
  const fs::path d = fresh("modes_ref");
  const std::vector<std::complex<double>> heave = {0, 0, 1, 0, 0, 1, 0, 0, 1},
                                          pitch = {0, 0, -1, 0, 0, 0, 0, 0, 1};
  write(d / "modes.json", modes_file({{10.0, "heave", heave}, {12.0, "pitch", pitch}}).dump());
  write(d / "table.csv", "mode,fe_hz,exp_hz\nheave,8,12.5\nroll,7,7\npitch,12,10\n");
  ReportOptions o;
  o.reference = d / "table.csv";
  const json ref = collect_report_data({d}, o)["modes"][0]["reference"];
  ASSERT_EQ(ref["rows"].size(), 3u);
  EXPECT_EQ(ref["columns"], json::array({"fe_hz", "exp_hz"}));
  // heave: (10 - 8) / 8 = +25 %, (10 - 12.5) / 12.5 = -20 %; pitch (12 - 10) / 10 = +20 %.
  EXPECT_NEAR(ref["rows"][0]["errors_percent"][0].get<double>(), 25.0, 1e-12);
  EXPECT_NEAR(ref["rows"][0]["errors_percent"][1].get<double>(), -20.0, 1e-12);
  EXPECT_TRUE(ref["rows"][1]["ours_hz"].is_null());  // no roll among ours
  EXPECT_NEAR(ref["rows"][2]["errors_percent"][0].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(ref["rows"][2]["errors_percent"][1].get<double>(), 20.0, 1e-12);
}

TEST(ReportData, MacOfTwoModesSetsIsOneForAScaledShapeAndZeroForAnOrthogonalOne) {
  const fs::path a = fresh("set_a"), b = fresh("set_b");
  // heave (1, 1, 1) and pitch (-1, 0, 1) are orthogonal; set b has each scaled by a complex
  // factor (the MAC does not see a scale) and its modes in the other order.
  const std::vector<std::complex<double>> heave = {0, 0, 1, 0, 0, 1, 0, 0, 1},
                                          pitch = {0, 0, -1, 0, 0, 0, 0, 0, 1};
  auto scaled = [](std::vector<std::complex<double>> v, std::complex<double> s) {
    for (auto& x : v) x *= s;
    return v;
  };
  write(a / "modes.json", modes_file({{8.0, "heave", heave}, {10.0, "pitch", pitch}}).dump());
  write(b / "modes.json", modes_file({{9.5, "pitch", scaled(pitch, {0.0, -3.0})},
                                      {8.2, "heave", scaled(heave, {2.0, 1.0})}})
                              .dump());
  const json r = collect_report_data({a, b});
  ASSERT_EQ(r["mac"].size(), 1u);
  const json& m = r["mac"][0]["values"];
  // Round-off of the sums over 9 terms: 1e-12.
  EXPECT_NEAR(m[0][0].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(m[0][1].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(m[1][0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(m[1][1].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(r["mac"][0]["rows"], json::array({"1:heave", "2:pitch"}));
}

TEST(ReportData, DiagnosisIsPassedThroughWithItsSource) {
  const fs::path d = fresh("diagnose");
  write(d / "diagnosis.json", R"({"significant": true, "error_before": 0.2, "cause": null,
    "candidates": [{"kind": "joint_compliance", "location": "engine.p1", "parameters": {"k": 1e5}, "score": 3.5, "error_after": 0.05}]})");
  const json r = collect_report_data({d});
  ASSERT_EQ(r["diagnoses"].size(), 1u);
  EXPECT_EQ(r["diagnoses"][0]["source"], "diagnose");
  EXPECT_TRUE(r["diagnoses"][0]["significant"].get<bool>());
  EXPECT_DOUBLE_EQ(r["diagnoses"][0]["candidates"][0]["parameters"]["k"].get<double>(), 1e5);
}

TEST(ReportData, InputsThatHoldNoResultAreRefusedWithTheirName) {
  const fs::path empty = fresh("empty");
  try {
    collect_report_data({empty});
    FAIL() << "an empty folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(empty.string() + ": holds none of modes.json"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      try { collect_report_data({kOut / "no_such_folder"}); } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("no_such_folder: no such file or folder"),
                  std::string::npos)
            << e.what();
        throw;
      },
      std::runtime_error);
}

TEST(ReportData, MalformedFrfTableNamesFileLineAndColumn) {
  const fs::path d = fresh("bad_frf");
  write(d / "frf.csv", "frequency_hz,P1_re,P1_im\n1,0.5,0.25\n2,0.5,abc\n");
  try {
    collect_report_data({d});
    FAIL() << "a malformed FRF table was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frf.csv:3: 'abc' in column 'P1_im' is not a number"),
              std::string::npos)
        << e.what();
  }
}

TEST(ReportData, TimeHistoriesOfOneFolderAreOneSourceWithTheirRunsNamed) {
  // analyze writes both couplings into one folder: one source, two runs, each probe's samples
  // as written (metres), a --var column under its own header.
  const fs::path d = fresh("analyze");
  write(d / "transient_strong.csv", "time_s,P1_m,P2_m\n0,0,0\n0.5,-0.002,0.001\n1,-0.003,0.0015\n");
  write(d / "transient_cosim.csv", "time_s,P1_m,P2_m\n0,0,0\n0.5,-0.0021,0.001\n1,-0.0031,0.0016\n");
  write(d / "summary.txt", "mowersim analyze example\n");
  const json r = collect_report_data({d});
  ASSERT_EQ(r["transients"].size(), 2u);
  const json& strong = r["transients"][0];
  EXPECT_EQ(strong["source"], "analyze");
  EXPECT_EQ(r["transients"][1]["source"], "analyze");
  EXPECT_EQ(strong["run"], "strong coupling (IDA + KLU)");
  EXPECT_EQ(r["transients"][1]["run"], "co-simulation");
  ASSERT_EQ(strong["time_s"].size(), 3u);
  EXPECT_DOUBLE_EQ(strong["time_s"][1].get<double>(), 0.5);
  ASSERT_EQ(strong["curves"].size(), 2u);
  EXPECT_EQ(strong["curves"][0]["name"], "P1");
  EXPECT_EQ(strong["curves"][0]["unit"], "m");
  EXPECT_DOUBLE_EQ(strong["curves"][0]["values"][2].get<double>(), -0.003);
  EXPECT_DOUBLE_EQ(r["transients"][1]["curves"][1]["values"][2].get<double>(), 0.0016);
  EXPECT_EQ(r["transients"][1]["summary"], "mowersim analyze example\n");

  const fs::path v = fresh("simulate");
  write(v / "cosim.csv", "time_s,P1_m,body.vz [m/s]\n0,0,0\n0.01,1e-4,0.02\n");
  const json s = collect_report_data({v / "cosim.csv"});
  ASSERT_EQ(s["transients"].size(), 1u);
  EXPECT_TRUE(s["frf"].empty()) << "a time history read as an FRF table";
  EXPECT_EQ(s["transients"][0]["run"], "co-simulation");
  EXPECT_EQ(s["transients"][0]["curves"][1]["name"], "body.vz [m/s]");
  EXPECT_EQ(s["transients"][0]["curves"][1]["unit"], "");
}

TEST(ReportData, MalformedTimeHistoryNamesFileAndLine) {
  const fs::path d = fresh("bad_transient");
  write(d / "strong.csv", "time_s,P1_m\n0,0\n0.1\n");
  try {
    collect_report_data({d});
    FAIL() << "a time history with a short row was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("strong.csv:3: 1 fields, the header has 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(ReportPage, WritesThePageAndItsJsonAndTheDataSurvivesInlining) {
  const fs::path d = fresh("page");
  // A name that would end the <script> element early if it were not escaped.
  write(d / "frf.csv", "frequency_hz,</script><b>x_re,</script><b>x_im\n1,1,0\n");
  write_report({d}, d / "report.html");
  ASSERT_TRUE(fs::exists(d / "report.json"));
  std::ifstream in(d / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto begin = html.find("id=\"report-data\">");
  ASSERT_NE(begin, std::string::npos);
  const auto from = begin + std::string("id=\"report-data\">").size();
  const auto end = html.find("</script>", from);
  const json inlined = json::parse(html.substr(from, end - from));
  EXPECT_EQ(inlined["frf"][0]["curves"][0]["name"], "</script><b>x");
  std::ifstream js(d / "report.json");
  EXPECT_EQ(json::parse(js), inlined);
  // Nothing in the page points outside it: no external script, style sheet or frame.
  for (const char* s : {"<script src", "<link", "<iframe", "@import"})
    EXPECT_EQ(html.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace mowersim::report::testing
