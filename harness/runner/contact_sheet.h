#pragma once
// Labelled contact sheets for `gooch figures`: renders side by side in rows,
// a real-text label under each (OpenImageIO's render_text with DejaVu Sans),
// a title and a caption above, like the paper's comparison figures.
//
// Text is never cut: every line is measured (OpenImageIO's text_size) and
// wrapped at spaces to the width it has (the title and caption to the
// sheet, a label to its cell); a word wider than that widens the sheet or
// the cell instead of running off it.

#include <functional>
#include <string>
#include <vector>

#include "harness/image/image.h"

namespace gooch::runner {

struct SheetCell {
  const ImageF* image = nullptr;
  std::string label;
};

struct SheetLayout {
  int margin = 16;
  int label_font_px = 17;
  int title_font_px = 22;
  int caption_font_px = 15;
  double line_spacing = 1.3;  // baseline to baseline, over the font size
};

// The font used for labels; throws gooch::Error(ExitCode::input) naming the
// paths tried when none exists (Debian: fonts-dejavu-core).
std::string label_font_path();

// Pixel width of a line of text (its ink, from the origin's left side).
using TextWidth = std::function<int(const std::string& line)>;

// Greedy word wrap: splits `text` at spaces (and at explicit '\n') into
// lines no wider than `max_width` by `width`. A single word wider than
// `max_width` stays whole on its own line: callers make room for the widest
// word (widest_word) before wrapping. Runs of spaces collapse to one.
std::vector<std::string> wrap_text(const std::string& text, int max_width, const TextWidth& width);

// The widest single word of `text` by `width` (0 for no words).
int widest_word(const std::string& text, const TextWidth& width);

// The largest sheet compose_sheet makes: 32768 pixels a side and 2^26
// pixels in all (1 GiB of RGBA float; the paper's sheets are under 10M).
inline constexpr int kMaxSheetSide = 32768;
inline constexpr long long kMaxSheetPixels = 1LL << 26;

// Composes the sheet (RGBA, white paper): the title, the caption (may be
// empty) and the rows of cells, each cell's label under it. Cells of one row
// may differ in size. A sheet over kMaxSheetSide or kMaxSheetPixels throws
// gooch::Error(ExitCode::unsupported) with its size, found as the layout
// grows (before more cells are measured or pixels allocated).
ImageF compose_sheet(const std::string& title, const std::string& caption,
                     const std::vector<std::vector<SheetCell>>& rows, const SheetLayout& layout = {});

}  // namespace gooch::runner
