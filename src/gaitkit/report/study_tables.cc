#include "gaitkit/report/study_tables.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "gaitkit/util/csv_writer.h"
#include "gaitkit/util/number_format.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {
namespace fs = std::filesystem;
using json = nlohmann::json;
namespace {

// A study number: 10 significant digits, an empty cell when not finite (not measured).
CsvWriter& Num(CsvWriter& w, double v) {
  return std::isfinite(v) ? w.Text(FormatSignificant(v, 10)) : w.Empty();
}

bool ReadJson(const fs::path& path, json* out, std::string* error) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    *out = json::parse(in);
    return true;
  } catch (const json::exception& e) {
    *error = path.string() + ": not valid JSON: " + e.what();
    return false;
  }
}

std::string Joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

}  // namespace

std::string StudySubjectName(const StudyTrial& trial) { return trial.subject.stem().string(); }

std::vector<StudyTrialResult> GatherStudyResults(const StudyManifest& manifest,
                                                 const fs::path& out_dir) {
  std::vector<StudyTrialResult> results;
  for (const StudyTrial& t : manifest.trials) {
    StudyTrialResult r;
    r.trial = t;
    r.dir = out_dir / "trials" / t.id;
    json status;
    std::string error;
    const bool have_status = ReadJson(r.dir / "status.json", &status, &error);
    if (have_status && status.value("status", "") == "failed") {
      r.status = "failed";
      r.error = status.value("error", "gaitkit run failed (no message)");
    } else if (ReadJson(r.dir / "summary.json", &r.summary, &error)) {
      r.status = "ok";
    } else {
      r.status = error.empty() ? "not run" : "failed";
      r.error = error.empty() ? "no summary.json in " + r.dir.string() : error;
    }
    if (r.status == "ok" && r.summary.contains("quality") &&
        r.summary["quality"].contains("warnings")) {
      for (const json& w : r.summary["quality"]["warnings"]) {
        if (w.is_string()) r.flags.push_back(w.get<std::string>());
      }
    }
    if (have_status && status.contains("report_error")) {
      r.flags.push_back("report.html: " + status["report_error"].get<std::string>());
    }
    results.push_back(r);
  }
  return results;
}

std::vector<StudyColumn> StudyNumericColumns(const std::vector<StudyTrialResult>& results) {
  std::vector<StudyColumn> columns;
  auto add = [&](const std::string& name, const std::string& pointer) {
    for (const StudyColumn& c : columns) {
      if (c.name == name) return;
    }
    columns.push_back({name, json::json_pointer(pointer)});
  };
  for (const char* key : {"step_length_mm", "step_frequency_hz", "step_velocity_mm_s", "mass_g"}) {
    add(std::string("table1_") + key, std::string("/table1/") + key);
  }
  for (const char* key : {"stride_length_mm", "stride_length_sd_mm", "step_length_mm",
                          "stride_frequency_hz", "stride_frequency_sd_hz", "velocity_mm_s",
                          "duty_factor", "duty_factor_sd", "double_support_fraction", "strides"}) {
    add(key, std::string("/gait/") + key);
  }
  for (const StudyTrialResult& r : results) {
    if (r.status != "ok" || !r.summary.contains("link_lengths_mm")) continue;
    for (const auto& [leg, segments] : r.summary["link_lengths_mm"].items()) {
      for (const auto& [segment, value] : segments.items()) {
        add(leg + "_" + segment + "_mm", "/link_lengths_mm/" + leg + "/" + segment);
      }
    }
  }
  for (const StudyTrialResult& r : results) {
    if (r.status != "ok" || !r.summary.contains("angles_deg")) continue;
    for (const auto& [leg, joints] : r.summary["angles_deg"].items()) {
      for (const auto& [joint, range] : joints.items()) {
        for (const char* end : {"min", "max"}) {
          add(leg + "_" + joint + "_" + end + "_deg",
              "/angles_deg/" + leg + "/" + joint + "/" + end);
        }
      }
    }
  }
  for (const char* key : {"mean_kinetic_energy_mj", "mechanical_power_mw", "contact_time_s",
                          "metabolic_power_w", "efficiency"}) {
    add(std::string(key) + (std::string(key) == "efficiency" ? "_percent" : ""),
        std::string("/energy/") + key);
  }
  add("tracked_fraction", "/quality/tracked_fraction");
  add("fit_rms_mm", "/quality/fit_rms_mm");
  add("frames", "/frames");
  add("fps", "/fps");
  return columns;
}

double StudyValue(const json& summary, const StudyColumn& column) {
  if (!summary.contains(column.pointer)) return std::numeric_limits<double>::quiet_NaN();
  const json& v = summary[column.pointer];
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string StudyTrialsCsv(const StudyManifest& manifest,
                           const std::vector<StudyTrialResult>& results) {
  const std::vector<StudyColumn> columns = StudyNumericColumns(results);
  CsvWriter w;
  w.Text("trial").Text("line").Text("status").Text("flagged");
  for (const std::string& f : manifest.free_columns) w.Quoted(f);
  w.Text("subject").Text("source").Text("treadmill");
  for (const StudyColumn& c : columns) w.Text(c.name);
  w.Text("flags").Text("error").EndRow();
  for (const StudyTrialResult& r : results) {
    w.Quoted(r.trial.id).Int(r.trial.line).Text(r.status).Int(r.Flagged() ? 1 : 0);
    for (const auto& [name, value] : r.trial.free) w.Quoted(value);
    const fs::path& source = r.trial.video.empty() ? r.trial.markers : r.trial.video;
    w.Quoted(StudySubjectName(r.trial)).Quoted(source.string()).Quoted(r.trial.treadmill);
    for (const StudyColumn& c : columns) Num(w, StudyValue(r.summary, c));
    w.Quoted(Joined(r.flags)).Quoted(r.error).EndRow();
  }
  return w.Take();
}

std::string StudySummaryCsv(const StudyManifest& manifest,
                            const std::vector<StudyTrialResult>& results) {
  const std::vector<StudyColumn> columns = StudyNumericColumns(results);
  // group_by -> group value -> the ok trials in it, in manifest order.
  std::vector<std::pair<std::string, std::map<std::string, std::vector<const StudyTrialResult*>>>>
      groupings;
  groupings.push_back({"all", {}});
  groupings.push_back({"subject", {}});
  for (const std::string& f : manifest.free_columns) groupings.push_back({f, {}});
  for (const StudyTrialResult& r : results) {
    if (r.status != "ok") continue;
    groupings[0].second["all"].push_back(&r);
    groupings[1].second[StudySubjectName(r.trial)].push_back(&r);
    for (std::size_t i = 0; i < r.trial.free.size(); ++i) {
      if (!r.trial.free[i].second.empty()) {
        groupings[2 + i].second[r.trial.free[i].second].push_back(&r);
      }
    }
  }
  CsvWriter w("group_by,group,quantity,n,mean,sd,ci95_half_width,ci95_low,ci95_high");
  for (const auto& [group_by, groups] : groupings) {
    for (const auto& [group, members] : groups) {
      for (const StudyColumn& c : columns) {
        std::vector<double> values;
        for (const StudyTrialResult* r : members) {
          const double v = StudyValue(r->summary, c);
          if (std::isfinite(v)) values.push_back(v);
        }
        if (values.empty()) continue;
        const double mean = Mean(values), sd = SampleSD(values), half = Ci95HalfWidth(values);
        w.Quoted(group_by).Quoted(group).Text(c.name).Int(static_cast<long long>(values.size()));
        Num(w, mean), Num(w, sd), Num(w, half), Num(w, mean - half), Num(w, mean + half);
        w.EndRow();
      }
    }
  }
  return w.Take();
}

std::string StudyErrorsCsv(const StudyManifest& manifest,
                           const std::vector<StudyTrialResult>& results) {
  CsvWriter w("line,column,column_name,trial,message");
  for (const StudyRowError& e : manifest.errors) {
    w.Int(e.line).Int(e.column).Quoted(e.column_name).Quoted(e.trial_id).Quoted(e.message).EndRow();
  }
  for (const StudyTrialResult& r : results) {
    if (r.status == "ok") continue;
    w.Int(r.trial.line).Int(0).Empty().Quoted(r.trial.id);
    w.Quoted(manifest.file.string() + ":" + std::to_string(r.trial.line) + ": trial '" +
             r.trial.id + "' " + r.status + ": " + r.error);
    w.EndRow();
  }
  return w.Take();
}

}  // namespace gaitkit
