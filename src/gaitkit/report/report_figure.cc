#include "gaitkit/report/report_figure.h"

#include "gaitkit/util/error.h"

namespace gaitkit {

ReportFigure DrawFigure(std::string id, std::string section, std::string title,
                        std::string caption, const std::function<GnuplotFigure()>& make) {
  ReportFigure f{std::move(id), std::move(section), std::move(title), std::move(caption), "", ""};
  try {
    f.svg = RenderGnuplotSvg(make());
  } catch (const Error& e) {
    f.left_out = e.what();
  }
  return f;
}

}  // namespace gaitkit
