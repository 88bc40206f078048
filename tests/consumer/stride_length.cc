// stride_length SUBJECT.yaml markers.csv: the installed gaitkit library as a user's program
// would use it. Reads the subject, fits the leg model to the markers, finds the strides and
// prints the mean stride length in mm.

#include <cmath>
#include <cstdio>
#include <exception>

#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/util/error.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: stride_length SUBJECT.yaml markers.csv\n");
    return 2;
  }
  try {
    const gaitkit::Subject subject = gaitkit::LoadSubject(argv[1]);
    const std::vector<gaitkit::MarkerRow> rows = gaitkit::ReadMarkersCsv(argv[2]);
    gaitkit::TrialFit fit = gaitkit::FitTrial(subject, rows, subject.fit);
    const gaitkit::GaitAnalysis gait = gaitkit::AnalyseTrialGait(subject, rows, fit);
    std::printf("stride_length_mm %.3f strides %zu\n", 1e3 * gait.summary.stride_length_m.mean,
                gait.strides.size());
    return std::isfinite(gait.summary.stride_length_m.mean) ? 0 : 1;
  } catch (const gaitkit::Error& e) {
    std::fprintf(stderr, "stride_length: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stride_length: internal error: %s\n", e.what());
    return 3;
  }
}
