#pragma once

// One figure of the trial report: drawn (an SVG from gnuplot) or left out with the reason.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gaitkit/report/gnuplot_svg.h"
#include "gaitkit/report/trial_folder.h"

namespace gaitkit {

struct ReportFigure {
  std::string id;       // file stem: figures/<id>.svg, and the element id in the page
  std::string section;  // the page section it belongs to
  std::string title, caption;
  std::string svg;       // the SVG document; empty when left out or not drawn yet
  std::string left_out;  // why it is not drawn (a missing input, a failed plot)
  std::optional<GnuplotFigure> plot;  // planned, until DrawFigures draws it
  bool Drawn() const { return !svg.empty(); }
};

// Builds the figure with `make` (which returns the gnuplot figure, or throws Error with the
// reason the data cannot be drawn), to be drawn by DrawFigures; an Error becomes the
// `left_out` reason.
ReportFigure PlanFigure(std::string id, std::string section, std::string title,
                        std::string caption, const std::function<GnuplotFigure()>& make);

// Draws every planned figure, all in one gnuplot process; a figure gnuplot cannot draw gets
// gnuplot's message as its `left_out` reason.
void DrawFigures(std::vector<ReportFigure>* figures);

// The figure families, each in its own file.
std::vector<ReportFigure> KinematicsFigures(const TrialFolder& trial);  // angles, footfall,
                                                                       // sticks, workspace, hip
std::vector<ReportFigure> EnergyFigures(const TrialFolder& trial);
std::vector<ReportFigure> QualityFigures(const TrialFolder& trial);

}  // namespace gaitkit
