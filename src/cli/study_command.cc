// gaitkit study study.csv -o OUT [-j N] [--profile P]: every trial of a manifest through
// pipelines/Snakefile (Snakemake), then the study tables. Two internal steps the Snakefile
// calls: --plan (the valid rows as JSON, the bad rows with their line and column) and
// --gather (study/trials.csv, summary.csv, errors.csv, report.html). The plan also lists the
// shared calibration jobs of rows that give board views instead of camera.yaml / plane.yaml.

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/command.h"
#include "gaitkit/io/study_manifest.h"
#include "gaitkit/report/study_report.h"
#include "gaitkit/report/study_tables.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"

extern char** environ;

namespace gaitkit::cli {
namespace fs = std::filesystem;
namespace {

nlohmann::json PlanJson(const StudyManifest& m) {
  nlohmann::json plan = {{"manifest", fs::absolute(m.file).string()},
                         {"trials", nlohmann::json::array()},
                         {"errors", nlohmann::json::array()}};
  const auto strings = [](const std::vector<fs::path>& paths) {
    nlohmann::json list = nlohmann::json::array();
    for (const fs::path& p : paths) list.push_back(p.string());
    return list;
  };
  for (const StudyTrial& t : m.trials) {
    plan["trials"].push_back({{"id", t.id},
                              {"line", t.line},
                              {"args", t.RunArguments()},
                              {"inputs", strings(t.Inputs())},
                              {"camera_job", t.camera_job},
                              {"plane_job", t.plane_job}});
  }
  // The shared calibration jobs (io/study_calibration.h); paths of their outputs are relative
  // to the output folder.
  plan["cameras"] = nlohmann::json::array();
  for (const StudyCameraJob& c : m.camera_jobs) {
    plan["cameras"].push_back({{"id", c.id},
                               {"board", c.board},
                               {"images", strings(c.images)},
                               {"inputs", strings(c.Inputs())},
                               {"camera", c.CameraFile().string()},
                               {"lines", c.lines}});
  }
  plan["planes"] = nlohmann::json::array();
  for (const StudyPlaneJob& p : m.plane_jobs) {
    StudyCameraJob camera_job;
    camera_job.id = p.camera_job;
    plan["planes"].push_back(
        {{"id", p.id},
         {"board", p.board},
         {"image", p.image.string()},
         {"camera_job", p.camera_job},
         {"camera", p.camera_job.empty() ? p.camera.string() : camera_job.CameraFile().string()},
         {"inputs", strings(p.Inputs())},
         {"plane", p.PlaneFile().string()},
         {"lines", p.lines}});
  }
  for (const StudyRowError& e : m.errors) {
    plan["errors"].push_back({{"line", e.line},
                              {"column", e.column},
                              {"column_name", e.column_name},
                              {"trial", e.trial_id},
                              {"message", e.message}});
  }
  return plan;
}

int Gather(const StudyManifest& m, const fs::path& out) {
  const std::vector<StudyTrialResult> results = GatherStudyResults(m, out);
  fs::create_directories(out / "study");
  WriteFileAtomically(out / "study" / "trials.csv", StudyTrialsCsv(m, results), true);
  WriteFileAtomically(out / "study" / "summary.csv", StudySummaryCsv(m, results), true);
  WriteFileAtomically(out / "study" / "errors.csv", StudyErrorsCsv(m, results), true);
  WriteFileAtomically(out / "study" / "report.html", StudyReportHtml(m, results), true);
  int ok = 0;
  for (const StudyTrialResult& r : results) ok += r.status == "ok";
  std::cout << "study: " << ok << " of " << results.size() << " trials finished, "
            << m.errors.size() << " manifest rows could not run; wrote " << (out / "study").string()
            << "/{trials.csv,summary.csv,errors.csv,report.html}\n";
  return kExitOk;
}

// The workflow: --snakefile, else $GAITKIT_SNAKEFILE, else an installed gaitkit's
// (<prefix>/share/gaitkit/pipelines, beside <prefix>/bin), else the source tree's.
fs::path FindSnakefile(const std::string& given, const fs::path& self) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("GAITKIT_SNAKEFILE")) return env;
  const fs::path installed =
      self.parent_path().parent_path() / "share" / "gaitkit" / "pipelines" / "Snakefile";
  if (!self.empty() && fs::exists(installed)) return installed;
  return fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "Snakefile";
}

int RunProcess(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawn = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  Check(spawn == 0, "cannot start " + argv[0] + " (is snakemake installed? " +
                        "scripts/install_deps.sh installs it)");
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

Command StudyCommand() {
  return {"study",
          "Many trials from a study.csv through pipelines/Snakefile (locally or on SLURM) -> "
          "study/trials.csv, summary.csv, report.html",
          [](CLI::App* sub) -> Action {
            auto manifest = std::make_shared<std::string>();
            auto out = std::make_shared<std::string>();
            auto jobs = std::make_shared<int>(1);
            auto profile = std::make_shared<std::string>();
            auto snakefile = std::make_shared<std::string>();
            auto plan = std::make_shared<bool>(false);
            auto gather = std::make_shared<bool>(false);
            auto dry_run = std::make_shared<bool>(false);
            sub->add_option("MANIFEST", *manifest, "study.csv: one row per trial")->required();
            sub->add_option("-o,--out", *out, "Output folder (trials/<id>/, study/)")->required();
            CLI::Option* jobs_opt =
                sub->add_option("-j,--jobs", *jobs,
                                "Trials at once: local cores (default 1), or cluster jobs "
                                "(default: the profile's)")
                    ->check(CLI::PositiveNumber);
            sub->add_option("--profile", *profile,
                            "Snakemake profile: a folder, or a name under pipelines/profiles/ "
                            "(slurm)");
            sub->add_option("--snakefile", *snakefile,
                            "The workflow (default: $GAITKIT_SNAKEFILE or pipelines/Snakefile)");
            sub->add_flag("-n,--dry-run", *dry_run, "Show what would run, run nothing");
            auto* plan_flag = sub->add_flag(
                "--plan", *plan, "Internal (the Snakefile's): print the manifest's trials as JSON");
            auto* gather_flag = sub->add_flag(
                "--gather", *gather, "Internal (the Snakefile's): write the study/ tables");
            plan_flag->excludes(gather_flag);
            return [=]() -> int {
              const StudyManifest m = ReadStudyManifest(*manifest);
              if (*plan) {
                std::cout << PlanJson(m).dump(1) << "\n";
                return kExitOk;
              }
              if (*gather) return Gather(m, *out);

              for (const StudyRowError& e : m.errors)
                std::cerr << "gaitkit study: " << e.message << "\n";
              std::error_code ec;
              const fs::path self = fs::read_symlink("/proc/self/exe", ec);
              const fs::path workflow = FindSnakefile(*snakefile, ec ? fs::path() : self);
              Check(fs::exists(workflow), workflow.string() +
                                              ": workflow not found; pass --snakefile or set "
                                              "GAITKIT_SNAKEFILE");
              fs::create_directories(*out);
              std::vector<std::string> argv = {
                  "snakemake",
                  "--snakefile",
                  fs::absolute(workflow).string(),
                  "--directory",
                  fs::absolute(*out).string(),
                  "--config",
                  "manifest=" + fs::absolute(*manifest).string(),
                  "gaitkit=" + (ec ? std::string("gaitkit") : self.string())};
              if (!profile->empty()) {
                fs::path p = *profile;
                const fs::path named = workflow.parent_path() / "profiles" / *profile;
                if (!fs::exists(p) && fs::exists(named)) p = named;
                argv.insert(argv.end(), {"--profile", fs::absolute(p).string()});
                if (jobs_opt->count() > 0) {
                  argv.insert(argv.end(), {"--jobs", std::to_string(*jobs)});
                }
              } else {
                argv.insert(argv.end(), {"--cores", std::to_string(*jobs)});
              }
              if (*dry_run) argv.push_back("--dry-run");
              const int code = RunProcess(argv);
              if (code != 0) {
                std::cerr << "gaitkit study: snakemake exited with " << code << " (its log is in "
                          << (fs::path(*out) / ".snakemake" / "log").string() << ")\n";
                return kExitInternal;
              }
              if (*dry_run) return kExitOk;
              const std::vector<StudyTrialResult> results = GatherStudyResults(m, *out);
              int failed = 0;
              for (const StudyTrialResult& r : results) {
                if (r.status == "ok") continue;
                ++failed;
                std::cerr << "gaitkit study: " << m.file.string() << ":" << r.trial.line
                          << ": trial '" << r.trial.id << "' " << r.status << ": " << r.error
                          << "\n";
              }
              std::cout << "study: " << results.size() - failed << " of "
                        << results.size() + m.errors.size() << " rows finished; see "
                        << (fs::path(*out) / "study" / "report.html").string() << "\n";
              return (failed > 0 || !m.errors.empty()) ? kExitBadInput : kExitOk;
            };
          }};
}

}  // namespace gaitkit::cli
