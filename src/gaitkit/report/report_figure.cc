#include "gaitkit/report/report_figure.h"

#include "gaitkit/util/error.h"

namespace gaitkit {

ReportFigure PlanFigure(std::string id, std::string section, std::string title,
                        std::string caption, const std::function<GnuplotFigure()>& make) {
  ReportFigure f{std::move(id), std::move(section), std::move(title), std::move(caption), "", "",
                 std::nullopt};
  try {
    f.plot = make();
  } catch (const Error& e) {
    f.left_out = e.what();
  }
  return f;
}

void DrawFigures(std::vector<ReportFigure>* figures) {
  std::vector<ReportFigure*> planned;
  std::vector<const GnuplotFigure*> plots;
  for (ReportFigure& f : *figures) {
    if (f.plot) planned.push_back(&f), plots.push_back(&*f.plot);
  }
  std::vector<RenderedSvg> drawn;
  try {
    drawn = RenderGnuplotSvgs(plots);
  } catch (const Error& e) {  // no gnuplot at all: every figure says so
    drawn.assign(plots.size(), RenderedSvg{"", e.what()});
  }
  for (std::size_t i = 0; i < planned.size(); ++i) {
    planned[i]->svg = std::move(drawn[i].svg);
    planned[i]->left_out = std::move(drawn[i].error);
    planned[i]->plot.reset();
  }
}

}  // namespace gaitkit
