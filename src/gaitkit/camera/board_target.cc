#include "gaitkit/camera/board_target.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"

namespace gaitkit {
namespace {

constexpr double kPointsPerMm = 72.0 / 25.4;

std::string Number(double value) { return FormatFixed(value, 4); }

// PNG's pHYs chunk (pixels per metre), inserted after IHDR, so image viewers and print dialogs
// know the intended size. OpenCV's encoder does not write it.
std::string WithPhysicalSize(const std::vector<uchar>& png, double dpi) {
  static const auto crc_table = [] {
    std::array<uint32_t, 256> table{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      table[n] = c;
    }
    return table;
  }();
  const uint32_t ppm = static_cast<uint32_t>(std::lround(dpi / 0.0254));
  std::string chunk = "pHYs";
  for (int i = 0; i < 2; ++i) {
    for (int shift = 24; shift >= 0; shift -= 8) chunk += static_cast<char>((ppm >> shift) & 0xff);
  }
  chunk += '\x01';  // unit: metre
  uint32_t crc = 0xffffffffu;
  for (char c : chunk) crc = crc_table[(crc ^ static_cast<uint8_t>(c)) & 0xff] ^ (crc >> 8);
  crc ^= 0xffffffffu;
  std::string out(png.begin(), png.end());
  // Signature (8) + IHDR chunk (4 length + 4 type + 13 data + 4 CRC) = 33 bytes.
  std::string insert = std::string("\0\0\0\x09", 4) + chunk;
  for (int shift = 24; shift >= 0; shift -= 8) insert += static_cast<char>((crc >> shift) & 0xff);
  out.insert(33, insert);
  return out;
}

}  // namespace

cv::Mat RenderBoardImage(const Board& board, double px_per_mm) {
  Check(px_per_mm > 0 && std::isfinite(px_per_mm), "board image: px_per_mm must be positive");
  const Eigen::Vector2d size = board.PatternSizeMm();
  const double margin = board.margin_mm;
  const int width = static_cast<int>(std::lround((size.x() + 2 * margin) * px_per_mm));
  const int height = static_cast<int>(std::lround((size.y() + 2 * margin) * px_per_mm));
  Check(width > 0 && height > 0 && static_cast<double>(width) * height < 4e8,
        "board image: " + std::to_string(width) + "x" + std::to_string(height) +
            " px is too large; lower --dpi");
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(255));
  for (const Eigen::Vector4d& r : board.BlackRectanglesMm()) {
    const int x0 = static_cast<int>(std::lround((r[0] + margin) * px_per_mm));
    const int y0 = static_cast<int>(std::lround((r[1] + margin) * px_per_mm));
    const int x1 = static_cast<int>(std::lround((r[0] + r[2] + margin) * px_per_mm));
    const int y1 = static_cast<int>(std::lround((r[1] + r[3] + margin) * px_per_mm));
    if (x1 > x0 && y1 > y0) {
      image(cv::Rect(x0, y0, x1 - x0, y1 - y0) & cv::Rect(0, 0, width, height)).setTo(0);
    }
  }
  return image;
}

std::string BoardPdf(const Board& board) {
  const Eigen::Vector2d size = board.PatternSizeMm();
  const double margin = board.margin_mm;
  const double page_w = (size.x() + 2 * margin) * kPointsPerMm;
  const double page_h = (size.y() + 2 * margin) * kPointsPerMm;
  std::ostringstream content;
  content << "0 g\n";
  for (const Eigen::Vector4d& r : board.BlackRectanglesMm()) {
    // PDF's y axis points up from the page's bottom edge.
    const double x = (r[0] + margin) * kPointsPerMm;
    const double y = page_h - (r[1] + r[3] + margin) * kPointsPerMm;
    content << Number(x) << " " << Number(y) << " " << Number(r[2] * kPointsPerMm) << " "
            << Number(r[3] * kPointsPerMm) << " re\n";
  }
  content << "f\n";
  // A caption in the bottom margin, when there is room, says what to check after printing.
  if (margin >= 4) {
    std::string caption = "gaitkit " + board.Spec() + "  (print at 100 %, no scaling; " +
                          "pattern " + Number(size.x()) + " x " + Number(size.y()) + " mm)";
    std::string escaped;
    for (char c : caption) {
      if (c == '(' || c == ')' || c == '\\') escaped += '\\';
      escaped += c;
    }
    content << "BT /F1 7 Tf " << Number(margin * kPointsPerMm) << " "
            << Number(margin * kPointsPerMm * 0.35) << " Td (" << escaped << ") Tj ET\n";
  }
  const std::string stream = content.str();

  std::vector<std::string> objects = {
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + Number(page_w) + " " + Number(page_h) +
          "] /Resources << /Font << /F1 5 0 R >> >> /Contents 4 0 R >>",
      "<< /Length " + std::to_string(stream.size()) + " >>\nstream\n" + stream + "endstream",
      "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>",
  };
  std::string pdf = "%PDF-1.4\n";
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t xref = pdf.size();
  pdf += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (std::size_t offset : offsets) {
    char line[32];
    std::snprintf(line, sizeof(line), "%010zu 00000 n \n", offset);
    pdf += line;
  }
  pdf += "trailer\n<< /Size " + std::to_string(objects.size() + 1) +
         " /Root 1 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  return pdf;
}

void WriteBoardTarget(const Board& board, const std::string& path, double dpi, bool overwrite) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".pdf") {
    WriteFileAtomically(path, BoardPdf(board), overwrite);
  } else if (extension == ".png") {
    Check(dpi >= 50 && dpi <= 2400, path + ": --dpi must be in 50..2400, got " + Number(dpi));
    const cv::Mat image = RenderBoardImage(board, dpi / 25.4);
    std::vector<uchar> png;
    Check(cv::imencode(".png", image, png), path + ": PNG encoding failed");
    WriteFileAtomically(path, WithPhysicalSize(png, dpi), overwrite);
  } else {
    throw Error(path + ": unknown target format '" + extension + "'; expected .png or .pdf");
  }
}

}  // namespace gaitkit
