#include "gaitkit/io/deeplabcut_csv.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/input_limits.h"

namespace gaitkit {
namespace {

std::string Where(const std::filesystem::path& path, int line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

std::string Joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string LineHead(const CsvLine& line) {
  std::string text;
  for (const std::string& c : line.cells) text += (text.empty() ? "" : ",") + c;
  return QuoteForMessage(text);
}

bool AllDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// The video frame of a data row: the index cell itself (video analysis), or the number in
// the image's name (labelled data, "img0042.png": DeepLabCut names extracted frames by their
// frame index).
int FrameOf(const CsvLine& line, std::size_t index_columns, const std::filesystem::path& path) {
  const std::string& cell = line.cells[index_columns - 1];
  const std::string expected =
      "expected a frame number, or an image name with the frame in it (img0042.png), got " +
      QuoteForMessage(cell);
  const std::string where =
      Where(path, line.number) + "column " + std::to_string(index_columns) + " (the frame index): ";
  std::string digits;
  if (AllDigits(cell)) {
    digits = cell;
  } else {
    std::string stem = cell.substr(
        cell.find_last_of("/\\") == std::string::npos ? 0 : cell.find_last_of("/\\") + 1);
    if (stem.find('.') != std::string::npos) stem.erase(stem.find_last_of('.'));
    std::size_t end = stem.find_last_of("0123456789");
    if (end == std::string::npos) throw Error(where + expected);
    std::size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
    digits = stem.substr(begin, end - begin + 1);
  }
  const std::string beyond = "expected a frame from 0 to " + std::to_string(kMaxFrameIndex) +
                             ", got " + QuoteForMessage(cell);
  if (digits.size() > 9) throw Error(where + beyond);
  const int frame = std::stoi(digits);
  if (frame > kMaxFrameIndex) throw Error(where + beyond);
  return frame;
}

struct Group {
  std::string individual, bodypart;
  int x = -1, y = -1, likelihood = -1;  // 0-based columns
};

}  // namespace

PixelPoints ReadDeepLabCutCsv(const std::filesystem::path& path, const DeepLabCutOptions& options) {
  {
    std::ifstream probe(path, std::ios::binary);
    char magic[4] = {0, 0, 0, 0};
    probe.read(magic, 4);
    Check(!(magic[0] == '\x89' && magic[1] == 'H' && magic[2] == 'D' && magic[3] == 'F'),
          path.string() +
              ": a DeepLabCut HDF5 (.h5) file; gaitkit reads DeepLabCut's CSV: analyse with "
              "save_as_csv=True or run deeplabcut.analyze_videos_converth5_to_csv");
  }
  const std::vector<CsvLine> lines = ReadCsvLines(path);
  Check(!lines.empty(), path.string() + ": empty file");
  const char* kLayout = " (DeepLabCut CSV header rows: scorer, [individuals,] bodyparts, coords)";
  std::size_t row = 0;
  const CsvLine& scorer = lines[row++];
  Check(scorer.cells[0] == "scorer", Where(path, scorer.number) +
                                         "expected the header row 'scorer,...'" + kLayout +
                                         ", got " + LineHead(scorer));
  const CsvLine* individuals = nullptr;
  if (row < lines.size() && lines[row].cells[0] == "individuals") individuals = &lines[row++];
  Check(row < lines.size() && lines[row].cells[0] == "bodyparts",
        Where(path, row < lines.size() ? lines[row].number : scorer.number + 1) +
            "expected the header row 'bodyparts,...'" + kLayout + ", got " +
            (row < lines.size() ? LineHead(lines[row]) : std::string("the end of the file")));
  const CsvLine& bodyparts = lines[row++];
  Check(row < lines.size() && lines[row].cells[0] == "coords",
        Where(path, row < lines.size() ? lines[row].number : bodyparts.number + 1) +
            "expected the header row 'coords,x,y,likelihood,...'" + kLayout + ", got " +
            (row < lines.size() ? LineHead(lines[row]) : std::string("the end of the file")));
  const CsvLine& coords = lines[row++];
  const std::size_t width = scorer.cells.size();
  std::vector<const CsvLine*> header = {&scorer, &bodyparts, &coords};
  if (individuals) header.insert(header.begin() + 1, individuals);
  for (const CsvLine* h : header) {
    Check(h->cells.size() == width, Where(path, h->number) + "expected " + std::to_string(width) +
                                        " cells, as in the scorer row, got " +
                                        std::to_string(h->cells.size()));
  }
  // The row index takes one column (a frame number or an image path) or three (labelled
  // data since DeepLabCut 2.2): the coords row is empty over them.
  std::size_t index_columns = 1;
  while (index_columns < width && coords.cells[index_columns].empty()) ++index_columns;
  Check(index_columns < width && index_columns <= 3,
        Where(path, coords.number) +
            "expected coords x, y[, likelihood] after one (or three) index columns, got " +
            LineHead(coords));
  // pandas writes a row of index names when the index is named: all data cells empty. A
  // frame with nothing detected is empty too, so a row whose index is a frame number or a
  // labelled-data image is data, never names.
  if (row < lines.size()) {
    const std::string& index = lines[row].cells[0];
    const bool frame_index =
        !index.empty() && index.find_first_not_of("0123456789") == std::string::npos;
    bool names_row = lines[row].cells.size() == width && !frame_index &&
                     index.find("labeled-data") == std::string::npos;
    for (std::size_t c = index_columns; names_row && c < width; ++c) {
      names_row = lines[row].cells[c].empty();
    }
    if (names_row) ++row;
  }

  // Columns come in groups of x, y[, likelihood] for one (individual, bodypart).
  std::vector<Group> groups;
  auto same = [&](std::size_t a, std::size_t b) {
    return bodyparts.cells[a] == bodyparts.cells[b] &&
           (!individuals || individuals->cells[a] == individuals->cells[b]);
  };
  for (std::size_t c = index_columns; c < width;) {
    Group g;
    g.bodypart = bodyparts.cells[c];
    g.individual = individuals ? individuals->cells[c] : "";
    const std::string col = "column " + std::to_string(c + 1) + ": ";
    Check(!g.bodypart.empty(),
          Where(path, bodyparts.number) + col + "expected a bodypart name, got an empty cell");
    Check(coords.cells[c] == "x", Where(path, coords.number) + col + "expected 'x' (bodypart '" +
                                      g.bodypart + "' starts here), got " +
                                      QuoteForMessage(coords.cells[c]));
    g.x = static_cast<int>(c++);
    Check(c < width && same(c, c - 1) && coords.cells[c] == "y",
          Where(path, coords.number) + "column " + std::to_string(c + 1) +
              ": expected 'y' of bodypart '" + g.bodypart + "', got " +
              (c < width ? QuoteForMessage(bodyparts.cells[c] + " " + coords.cells[c])
                         : std::string("the end of the row")));
    g.y = static_cast<int>(c++);
    if (c < width && same(c, c - 1)) {
      Check(coords.cells[c] == "likelihood",
            Where(path, coords.number) + "column " + std::to_string(c + 1) +
                ": expected 'likelihood' of bodypart '" + g.bodypart + "', got " +
                QuoteForMessage(coords.cells[c]));
      g.likelihood = static_cast<int>(c++);
    }
    for (const Group& other : groups) {
      Check(other.bodypart != g.bodypart || other.individual != g.individual,
            Where(path, bodyparts.number) + "column " + std::to_string(g.x + 1) + ": bodypart '" +
                g.bodypart + "' appears twice");
    }
    groups.push_back(g);
  }
  for (const Group& g : groups) {
    Check((g.likelihood >= 0) == (groups[0].likelihood >= 0),
          Where(path, coords.number) + "column " + std::to_string(g.x + 1) +
              ": expected every bodypart to have a likelihood column or none; '" + g.bodypart +
              "' differs from '" + groups[0].bodypart + "'");
  }

  // Multi-animal: one individual, plus the unique bodyparts (`single`).
  std::string chosen = options.individual;
  if (individuals) {
    std::vector<std::string> animals;
    for (const Group& g : groups) {
      if (g.individual != "single" &&
          std::find(animals.begin(), animals.end(), g.individual) == animals.end()) {
        animals.push_back(g.individual);
      }
    }
    if (chosen.empty()) {
      Check(animals.size() <= 1,
            Where(path, individuals->number) + "a multi-animal file with the individuals " +
                Joined(animals) + "; name the one to read with `individual:` in the mapping file");
      if (!animals.empty()) chosen = animals[0];
    } else {
      Check(std::find(animals.begin(), animals.end(), chosen) != animals.end(),
            Where(path, individuals->number) + "no individual '" + chosen +
                "' (the mapping's `individual`); the file has: " + Joined(animals));
    }
  } else {
    Check(chosen.empty(), path.string() + ": the mapping names the individual '" + chosen +
                              "', but this is a single-animal file (no individuals row)");
  }
  std::vector<Group> kept;
  for (const Group& g : groups) {
    if (!individuals || g.individual == chosen || g.individual == "single") kept.push_back(g);
  }

  PixelPoints points;
  points.source = path;
  points.format = PointFormat::kDeepLabCut;
  points.names_line = bodyparts.number;
  points.has_likelihood = kept.empty() ? false : kept[0].likelihood >= 0;
  for (const Group& g : kept) points.names.push_back(g.bodypart);
  points.samples.resize(kept.size());
  std::map<int, int> line_of_frame;
  for (; row < lines.size(); ++row) {
    const CsvLine& line = lines[row];
    Check(line.cells.size() == width, Where(path, line.number) + "expected " +
                                          std::to_string(width) + " cells, as in the header, got " +
                                          std::to_string(line.cells.size()));
    const int frame = FrameOf(line, index_columns, path);
    const auto [it, fresh] = line_of_frame.emplace(frame, line.number);
    Check(fresh, Where(path, line.number) + "frame " + std::to_string(frame) +
                     " again (first on line " + std::to_string(it->second) + ")");
    points.frames.push_back(frame);
    points.lines.push_back(line.number);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const Group& g = kept[k];
      PixelSample s;
      s.u_px = CsvNumber(line.cells[g.x], path, line.number, g.x + 1, g.bodypart + " x");
      s.v_px = CsvNumber(line.cells[g.y], path, line.number, g.y + 1, g.bodypart + " y");
      CheckMagnitude(s.u_px, kMaxAbsPixel,
                     Where(path, line.number) + "column " + std::to_string(g.x + 1) + " (" +
                         g.bodypart + " x)",
                     "a pixel coordinate");
      CheckMagnitude(s.v_px, kMaxAbsPixel,
                     Where(path, line.number) + "column " + std::to_string(g.y + 1) + " (" +
                         g.bodypart + " y)",
                     "a pixel coordinate");
      if (g.likelihood >= 0) {
        s.likelihood = CsvNumber(line.cells[g.likelihood], path, line.number, g.likelihood + 1,
                                 g.bodypart + " likelihood");
        if (s.Present()) {
          Check(s.likelihood >= 0 && s.likelihood <= 1,
                Where(path, line.number) + "column " + std::to_string(g.likelihood + 1) + " (" +
                    g.bodypart + " likelihood): expected a number in [0, 1], got " +
                    QuoteForMessage(line.cells[g.likelihood]));
        }
      }
      points.samples[k].push_back(s);
    }
  }
  Check(!points.frames.empty(), path.string() + ": no data rows after the header");
  return points;
}

}  // namespace gaitkit
