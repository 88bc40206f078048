#include "gaitkit/report/gnuplot_svg.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace fs = std::filesystem;
namespace {

constexpr double kPxPerMm = 96 / 25.4;  // CSS pixels, which SVG user units are

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A unique scratch folder, removed on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "gaitkit_plot_XXXXXX").string();
    Check(mkdtemp(pattern.data()) != nullptr, "report: cannot create a temporary folder in " +
                                                  fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void ReplaceAll(std::string* s, const std::string& from, const std::string& to) {
  for (std::size_t at = s->find(from); at != std::string::npos; at = s->find(from, at + to.size()))
    s->replace(at, from.size(), to);
}

}  // namespace

bool GnuplotAvailable() {
  // Asked once per process: the answer does not change during a run, and each question
  // costs a shell.
  static const bool available = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  return available;
}

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

namespace {

// The gnuplot commands that draw `figure` into `svg`: terminal, datablocks, the figure's own
// script. `reset session` first, so a figure drawn after others in one gnuplot process starts
// from the same state as one drawn alone (settings, variables and functions cleared).
std::string FigureScript(const GnuplotFigure& figure, const fs::path& svg) {
  const int width_px = static_cast<int>(std::lround(figure.width_mm * kPxPerMm));
  const int height_px = static_cast<int>(std::lround(figure.height_mm * kPxPerMm));
  std::ostringstream gp;
  gp << "reset session\n"
     << "set terminal svg size " << width_px << "," << height_px
     << " dynamic enhanced font 'DejaVu Sans,9' background rgb 'white'\n"
     << "set output " << GnuplotQuote(svg.string()) << "\n"
     << "set encoding utf8\nset datafile missing 'NaN'\n";
  char number[32];
  for (const auto& [name, rows] : figure.data) {
    gp << "$" << name << " << EOD\n";
    for (const std::vector<double>& row : rows) {
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (std::isfinite(row[i])) {
          std::snprintf(number, sizeof number, "%.7g", row[i]);
        } else {
          std::snprintf(number, sizeof number, "NaN");
        }
        gp << (i ? " " : "") << number;
      }
      gp << "\n";
    }
    gp << "EOD\n";
  }
  gp << figure.script << "\nunset output\n";
  return gp.str();
}

// Runs gnuplot once on `script` (in `scratch`); gnuplot's message when it fails, else empty.
std::string RunGnuplot(const std::string& script, const fs::path& scratch) {
  Check(GnuplotAvailable(),
        "report: gnuplot is not installed (apt-get install gnuplot, or scripts/install_deps.sh); it draws the figures");
  const fs::path file = scratch / "figures.gp", err = scratch / "stderr.txt";
  {
    std::ofstream out(file);
    out << script;
    Check(static_cast<bool>(out), "report: cannot write " + file.string());
  }
  const std::string command =
      "gnuplot " + GnuplotQuote(file.string()) + " 2>" + GnuplotQuote(err.string());
  const int status = std::system(command.c_str());
  std::string message = ReadAll(err);
  if (message.size() > 600) message = message.substr(0, 600) + "…";
  return status == 0 ? std::string() : message.empty() ? "gnuplot exited with an error" : message;
}

// The SVG gnuplot wrote for `figure`, with its journal size on the root element (the viewBox
// keeps the drawing scalable).
std::string ReadSvg(const GnuplotFigure& figure, const fs::path& svg) {
  Check(fs::is_regular_file(svg) && fs::file_size(svg) > 0, "report: gnuplot wrote no figure");
  std::string text = ReadAll(svg);
  char size[96];
  std::snprintf(size, sizeof size, "<svg width=\"%.0fmm\" height=\"%.0fmm\"", figure.width_mm,
                figure.height_mm);
  const std::size_t root = text.find("<svg");
  Check(root != std::string::npos, "report: gnuplot wrote no <svg> element");
  text.replace(root, 4, size);
  return text;
}

}  // namespace

std::string RenderGnuplotSvg(const GnuplotFigure& figure) {
  ScratchDir scratch;
  const fs::path svg = scratch.path() / "figure.svg";
  const std::string message = RunGnuplot(FigureScript(figure, svg), scratch.path());
  Check(message.empty(), "report: gnuplot failed: " + message);
  return ReadSvg(figure, svg);
}

std::vector<RenderedSvg> RenderGnuplotSvgs(const std::vector<const GnuplotFigure*>& figures) {
  std::vector<RenderedSvg> out(figures.size());
  if (figures.empty()) return out;
  ScratchDir scratch;
  auto svg_of = [&](std::size_t i) { return scratch.path() / ("figure" + std::to_string(i) + ".svg"); };
  std::string script;
  for (std::size_t i = 0; i < figures.size(); ++i) script += FigureScript(*figures[i], svg_of(i));
  // One gnuplot for every figure (its start-up, ~0.1 s, was most of a report's time). When
  // that fails, each figure alone, so a failure is told for the figure that caused it.
  if (RunGnuplot(script, scratch.path()).empty()) {
    try {
      for (std::size_t i = 0; i < figures.size(); ++i) out[i].svg = ReadSvg(*figures[i], svg_of(i));
      return out;
    } catch (const Error&) {
      // fall through: one at a time
    }
  }
  for (std::size_t i = 0; i < figures.size(); ++i) {
    try {
      out[i] = {RenderGnuplotSvg(*figures[i]), ""};
    } catch (const Error& e) {
      out[i] = {"", e.what()};
    }
  }
  return out;
}

std::string InlineSvg(const std::string& svg, const std::string& id_prefix) {
  std::string s = svg;
  const std::size_t root = s.find("<svg");
  if (root != std::string::npos) s = s.substr(root);
  // gnuplot's ids and their references: id='gp…', id="gp…", href='#gp…', url(#gp…).
  ReplaceAll(&s, "id='gp", "id='" + id_prefix + "gp");
  ReplaceAll(&s, "id=\"gp", "id=\"" + id_prefix + "gp");
  ReplaceAll(&s, "#gp", "#" + id_prefix + "gp");
  ReplaceAll(&s, "id=\"gnuplot_", "id=\"" + id_prefix + "gnuplot_");
  for (const char* box : {"greybox", "textbox"}) {
    ReplaceAll(&s, std::string("id='") + box, "id='" + id_prefix + box);
    ReplaceAll(&s, std::string("#") + box, "#" + id_prefix + box);
  }
  // The page sizes the figure to its column, a one-column figure to about half the page;
  // the mm size stays in the figures/ file.
  const std::size_t w = s.find(" width=\"");
  const std::size_t tag_end = s.find('>');
  if (w != std::string::npos && w < tag_end) {
    const double width_mm = std::atof(s.c_str() + w + 8);
    const std::size_t h_end = s.find('"', s.find(" height=\"", w) + 9);
    char style[64];
    std::snprintf(style, sizeof style, " style=\"max-width:%.0fpx\"", 6.0 * width_mm);
    s.replace(w, h_end + 1 - w, style);
  }
  return s;
}

}  // namespace gaitkit
