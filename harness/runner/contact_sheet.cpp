#include "harness/runner/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "harness/core/error.h"
#include "harness/image_io/image_backend.h"

namespace gooch::runner {

namespace {

std::vector<std::string> words_of(const std::string& paragraph) {
  std::istringstream in(paragraph);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::vector<std::string> paragraphs_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string p; std::getline(in, p);) out.push_back(p);
  return out;
}

// One font size's measurements: ink widths and the line box.
struct Font {
  const ImageBackend& backend;
  std::string file;
  int px = 0;
  int ascent = 0;       // pixels above the baseline
  int line_height = 0;  // baseline to baseline

  Font(const ImageBackend& b, std::string f, int size, double spacing) : backend(b), file(std::move(f)), px(size) {
    // Capital and descender: the tallest box a line of text can need.
    const TextBox box = backend.measure_text("ÅHgjy|", px, file);
    ascent = std::max(1, -box.y0);
    line_height = std::max(int(std::ceil(spacing * px)), ascent + std::max(0, box.y1) + 1);
  }
  int width(const std::string& line) const {
    const TextBox box = backend.measure_text(line, px, file);
    return box.x1 - std::min(0, box.x0);
  }
  TextWidth measure() const {
    return [this](const std::string& line) { return width(line); };
  }
};

void draw_lines(ImageF& sheet, const Font& font, int x, int top, const std::vector<std::string>& lines,
                const float ink[4]) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const TextBox box = font.backend.measure_text(lines[i], font.px, font.file);
    font.backend.draw_text(sheet, x - std::min(0, box.x0), top + font.ascent + int(i) * font.line_height, lines[i],
                           font.px, font.file, ink);
  }
}

}  // namespace

std::string label_font_path() {
  const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                              "/usr/share/fonts/TTF/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
  for (const char* c : candidates) {
    if (std::filesystem::exists(c)) return c;
  }
  throw Error(ExitCode::input,
              "no label font: tried /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf and others "
              "(install Debian's fonts-dejavu-core)");
}

std::vector<std::string> wrap_text(const std::string& text, int max_width, const TextWidth& width) {
  std::vector<std::string> lines;
  for (const std::string& paragraph : paragraphs_of(text)) {
    std::string line;
    for (const std::string& word : words_of(paragraph)) {
      const std::string longer = line.empty() ? word : line + " " + word;
      if (line.empty() || width(longer) <= max_width) {
        line = longer;
      } else {
        lines.push_back(line);
        line = word;
      }
    }
    lines.push_back(line);  // an empty paragraph keeps its blank line
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

int widest_word(const std::string& text, const TextWidth& width) {
  int widest = 0;
  for (const std::string& paragraph : paragraphs_of(text)) {
    for (const std::string& word : words_of(paragraph)) widest = std::max(widest, width(word));
  }
  return widest;
}

ImageF compose_sheet(const std::string& title, const std::string& caption,
                     const std::vector<std::vector<SheetCell>>& rows, const SheetLayout& layout) {
  const ImageBackend& backend = image_backend();
  const std::string font_file = label_font_path();
  const Font title_font(backend, font_file, layout.title_font_px, layout.line_spacing);
  const Font caption_font(backend, font_file, layout.caption_font_px, layout.line_spacing);
  const Font label_font(backend, font_file, layout.label_font_px, layout.line_spacing);
  const int m = layout.margin;
  constexpr int kLabelIndent = 2, kLabelGap = 6;

  // Widths: a cell is as wide as its image or its label's widest word; the
  // sheet as its widest row, or the widest word of its title or caption.
  // The caps, checked as the layout grows: a row of a million cells is
  // refused after the first few thousand are measured.
  const auto refuse_over_caps = [](long long w, long long h) {
    if (w > kMaxSheetSide || h > kMaxSheetSide || w * h > kMaxSheetPixels) {
      throw Error(ExitCode::unsupported, "the contact sheet would be at least " + std::to_string(w) + "x" +
                                             std::to_string(h) + " pixels, above the cap of " +
                                             std::to_string(kMaxSheetSide) + " a side and " +
                                             std::to_string(kMaxSheetPixels) + " in all (fewer or smaller cells)");
    }
  };
  std::vector<std::vector<int>> cell_widths;
  int width = 2 * m + 64;
  for (const auto& row : rows) {
    std::vector<int> widths;
    long long w = m;
    for (const SheetCell& c : row) {
      widths.push_back(std::max(c.image->width, kLabelIndent + widest_word(c.label, label_font.measure())));
      w += widths.back() + m;
      refuse_over_caps(w, 1);
    }
    cell_widths.push_back(std::move(widths));
    width = std::max(width, int(w));
  }
  width = std::max({width, 2 * m + widest_word(title, title_font.measure()),
                    2 * m + widest_word(caption, caption_font.measure())});
  refuse_over_caps(width, 1);

  const std::vector<std::string> title_lines = wrap_text(title, width - 2 * m, title_font.measure());
  const std::vector<std::string> caption_lines = wrap_text(caption, width - 2 * m, caption_font.measure());
  std::vector<std::vector<std::vector<std::string>>> label_lines;
  std::vector<int> row_image_heights, row_label_heights;
  int height = m + int(title_lines.size()) * title_font.line_height + m / 2;
  if (!caption_lines.empty()) height += int(caption_lines.size()) * caption_font.line_height + m / 2;
  height += m / 2;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    int image_h = 0;
    std::size_t lines = 0;
    std::vector<std::vector<std::string>> labels;
    for (std::size_t k = 0; k < rows[r].size(); ++k) {
      image_h = std::max(image_h, rows[r][k].image->height);
      labels.push_back(wrap_text(rows[r][k].label, cell_widths[r][k] - kLabelIndent, label_font.measure()));
      lines = std::max(lines, labels.back().size());
    }
    label_lines.push_back(std::move(labels));
    row_image_heights.push_back(image_h);
    row_label_heights.push_back(int(lines) * label_font.line_height);
    height += image_h + kLabelGap + row_label_heights.back() + m;
    refuse_over_caps(width, height);
  }

  ImageF sheet(width, height, 4, 1.0f);  // white paper
  const float ink[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  const float caption_ink[4] = {0.3f, 0.3f, 0.3f, 1.0f};
  int y = m;
  draw_lines(sheet, title_font, m, y, title_lines, ink);
  y += int(title_lines.size()) * title_font.line_height + m / 2;
  if (!caption_lines.empty()) {
    draw_lines(sheet, caption_font, m, y, caption_lines, caption_ink);
    y += int(caption_lines.size()) * caption_font.line_height + m / 2;
  }
  y += m / 2;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    int x = m;
    for (std::size_t k = 0; k < rows[r].size(); ++k) {
      // Composited over white ("over" with the cell's alpha), so transparent
      // backgrounds read as paper.
      const ImageF& img = *rows[r][k].image;
      for (int j = 0; j < img.height; ++j) {
        for (int i = 0; i < img.width; ++i) {
          const float a = img.channels >= 4 ? img.at(i, j, 3) : 1.0f;
          for (int c = 0; c < 3; ++c) {
            const float v = img.at(i, j, std::min(c, img.channels - 1));
            sheet.at(x + i, y + j, c) = v * a + (1.0f - a);
          }
          sheet.at(x + i, y + j, 3) = 1.0f;
        }
      }
      draw_lines(sheet, label_font, x + kLabelIndent, y + row_image_heights[r] + kLabelGap, label_lines[r][k], ink);
      x += cell_widths[r][k] + m;
    }
    y += row_image_heights[r] + kLabelGap + row_label_heights[r] + m;
  }
  return sheet;
}

}  // namespace gooch::runner
