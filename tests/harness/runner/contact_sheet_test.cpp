// Contact sheets never cut their text: titles, captions and labels wrap to
// the room they have, and a word wider than that widens the sheet. Checked on
// the pixels: every glyph of a text drawn on its own must land on the sheet
// (the ink adds up), and none may touch the sheet's edge or cross between cells.
#include <gtest/gtest.h>

#include "harness/image_io/image_backend.h"
#include "harness/runner/contact_sheet.h"

namespace gooch::runner {
namespace {

// Ink of a region: how much darker than white paper it is, summed.
double ink(const ImageF& image, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) sum += 1.0 - double(image.at(x, y, 0));
  }
  return sum;
}
double ink(const ImageF& image) { return ink(image, 0, 0, image.width, image.height); }

// The ink `text` leaves when drawn in one line on a canvas with room to spare:
// what the sheet must hold in full, however it wraps it.
double ink_of_one_line(const std::string& text, int font_px, float grey = 0.1f) {
  const ImageBackend& backend = image_backend();
  const std::string font = label_font_path();
  const TextBox box = backend.measure_text(text, font_px, font);
  ImageF canvas(box.width() + 40, box.y1 - box.y0 + 40, 4, 1.0f);
  const float color[4] = {grey, grey, grey, 1.0f};
  backend.draw_text(canvas, 20 - box.x0, 20 - box.y0, text, font_px, font, color);
  return ink(canvas);
}

// A blank cell (white, so every dark pixel of the sheet is text).
ImageF blank(int w, int h) { return ImageF(w, h, 4, 1.0f); }

TEST(WrapText, BreaksAtSpacesWithinTheWidth) {
  const TextWidth ten_per_char = [](const std::string& s) { return int(s.size()) * 10; };
  const std::vector<std::string> lines = wrap_text("SIG98 Fig. 7: changing hue and luminance", 120, ten_per_char);
  const std::vector<std::string> want{"SIG98 Fig.", "7: changing", "hue and", "luminance"};
  EXPECT_EQ(lines, want);
  for (const std::string& l : lines) EXPECT_LE(ten_per_char(l), 120) << l;
  // A word wider than the width stays whole, on its own line; explicit breaks hold.
  EXPECT_EQ(wrap_text("a supercalifragilistic b", 50, ten_per_char),
            (std::vector<std::string>{"a", "supercalifragilistic", "b"}));
  EXPECT_EQ(wrap_text("one\ntwo  three", 1000, ten_per_char), (std::vector<std::string>{"one", "two three"}));
  EXPECT_EQ(widest_word("a supercalifragilistic b", ten_per_char), 200);
  EXPECT_TRUE(wrap_text("", 100, ten_per_char).empty());
}

TEST(ContactSheet, ALongTitleWrapsAndEveryGlyphFitsInsideTheSheet) {
  // The Fig. 7 sheet is one 384 px cell wide; its title was cut at "lumi".
  const std::string title =
      "SIG98 Fig. 7: changing hue and luminance (eq. 3) + edges, with a title long enough to need three lines";
  const ImageF cell = blank(300, 40);
  const SheetLayout layout;
  const ImageF sheet = compose_sheet(title, "", {{{&cell, ""}}}, layout);

  // It wrapped rather than widened: the sheet is the cell's width plus margins.
  EXPECT_EQ(sheet.width, 300 + 2 * layout.margin);
  // Every glyph is on the sheet: the ink equals the title's drawn in one line
  // (the spaces at the breaks carry none; antialiasing at other x offsets
  // moves the sum by well under 1%).
  const double want = ink_of_one_line(title, layout.title_font_px);
  EXPECT_NEAR(ink(sheet), want, 0.01 * want);
  // And nothing runs to the edge: a frame of half a margin stays paper.
  const int f = layout.margin / 2;
  EXPECT_EQ(ink(sheet, 0, 0, f, sheet.height), 0.0);
  EXPECT_EQ(ink(sheet, sheet.width - f, 0, sheet.width, sheet.height), 0.0);
  EXPECT_EQ(ink(sheet, 0, 0, sheet.width, f), 0.0);
}

TEST(ContactSheet, AWordWiderThanTheCellsWidensTheSheet) {
  const std::string title = "Unbreakable_title_word_that_is_far_wider_than_the_single_small_cell";
  const ImageF cell = blank(64, 32);
  const SheetLayout layout;
  const ImageF sheet = compose_sheet(title, "", {{{&cell, ""}}}, layout);
  EXPECT_GT(sheet.width, 64 + 2 * layout.margin);
  const double want = ink_of_one_line(title, layout.title_font_px);
  EXPECT_NEAR(ink(sheet), want, 0.01 * want);
  EXPECT_EQ(ink(sheet, sheet.width - layout.margin / 2, 0, sheet.width, sheet.height), 0.0);
}

TEST(ContactSheet, CaptionsAndLabelsWrapInsideTheirRoom) {
  const std::string caption = "A caption of several words that is much longer than the sheet is wide, so it wraps.";
  const std::string label = "a label of many short words under a narrow cell";
  const ImageF a = blank(120, 40), b = blank(120, 40);
  const SheetLayout layout;
  const ImageF sheet = compose_sheet("", caption, {{{&a, label}, {&b, label}}}, layout);
  const int row_width = layout.margin + 120 + layout.margin + 120 + layout.margin;
  EXPECT_EQ(sheet.width, row_width);
  // Captions are drawn in a lighter grey than titles and labels.
  const double caption_ink = ink_of_one_line(caption, layout.caption_font_px, 0.3f);
  const double want = caption_ink + 2 * ink_of_one_line(label, layout.label_font_px);
  EXPECT_NEAR(ink(sheet), want, 0.01 * want);
  // The margin between the two cells stays paper below the caption (which
  // spans the sheet): the first label wrapped inside its cell instead of
  // running into the second.
  int below_caption = 0;
  for (int y = 1; y < sheet.height && !below_caption; ++y) {
    if (ink(sheet, 0, 0, sheet.width, y) >= 0.99 * caption_ink) below_caption = y;
  }
  ASSERT_GT(below_caption, 0);
  const int gap_x0 = layout.margin + 120 + 1, gap_x1 = 2 * layout.margin + 120 - 1;
  EXPECT_EQ(ink(sheet, gap_x0, below_caption, gap_x1, sheet.height), 0.0);
}

}  // namespace
}  // namespace gooch::runner
