#pragma once

// The report's figures are drawn by gnuplot (Debian's `gnuplot`), not by code of ours: a
// figure is a gnuplot script with its data inlined as datablocks, run once, and gnuplot's own
// SVG terminal writes the file. Chosen over Vega-Lite because the same SVG is both the journal
// figure under figures/ and the picture embedded in report.html: no JavaScript runtime is
// needed to make the files, and the page needs no script at all to show them.

#include <string>
#include <vector>

namespace gaitkit {

// Journal figure sizes: one column (85 mm) and two columns (174 mm) wide.
inline constexpr double kSingleColumnMm = 85, kDoubleColumnMm = 174;

struct GnuplotFigure {
  double width_mm = kDoubleColumnMm, height_mm = 90;
  // Datablocks: name (without the $) and rows of numbers (NaN breaks a line).
  std::vector<std::pair<std::string, std::vector<std::vector<double>>>> data;
  std::string script;  // plot commands; must not set the terminal or the output
};

// True when a gnuplot executable is on PATH.
bool GnuplotAvailable();

// Runs gnuplot on the figure and returns the SVG document, with its width and height in mm
// (the viewBox keeps it scalable). Throws Error with gnuplot's message when it fails.
std::string RenderGnuplotSvg(const GnuplotFigure& figure);

// Many figures drawn by one gnuplot process (the same SVGs as one RenderGnuplotSvg each, at a
// fraction of the start-up cost). Each result holds the SVG, or the error of that figure.
struct RenderedSvg {
  std::string svg, error;
};
std::vector<RenderedSvg> RenderGnuplotSvgs(const std::vector<const GnuplotFigure*>& figures);

// The SVG made fit for inlining into HTML: no XML prolog, and every id (gnuplot writes the
// same ids in every file) prefixed with `id_prefix` so figures on one page do not collide.
std::string InlineSvg(const std::string& svg, const std::string& id_prefix);

// Text quoted for a gnuplot string literal (single quotes).
std::string GnuplotQuote(const std::string& text);

}  // namespace gaitkit
