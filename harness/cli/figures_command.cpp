// gooch figures: the main job. Renders the paper suite and assembles the
// labelled contact sheets its [[figure]] tables describe, mirroring SIG98's
// comparison figures, with an index.html of captions and parameters.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "harness/cli/commands.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/image_io/image_backend.h"
#include "harness/image_io/image_io.h"
#include "harness/core/data_files.h"
#include "harness/report/html_report.h"
#include "harness/runner/case_renderer.h"
#include "harness/runner/contact_sheet.h"
#include "harness/runner/figure_measures.h"
#include "harness/suite/suite_file.h"

namespace gooch::cli {

namespace fs = std::filesystem;

struct FiguresOptions {
  gl::ContextOptions context;
  std::string suite = data_file("references/paper").string();
  std::string out = "out/figures";
  suite::LoadOptions load;
};

Run add_figures_command(CLI::App& app) {
  auto o = std::make_shared<FiguresOptions>();
  add_context_options(app, o->context);
  app.add_option("--suite", o->suite, "the suite whose [[figure]] tables to draw")->capture_default_str();
  app.add_option("--out", o->out, "output folder")->capture_default_str();
  add_read_outside_suite_option(app, o->load);
  return [o]() {
    const suite::Suite s = suite::load_suite(o->suite, o->load);
    if (s.figures.empty()) throw Error(ExitCode::input, s.file.string() + ": the suite has no [[figure]] tables");
    const fs::path out = output_folder(s, o->out, "figures");
    std::error_code ec;
    fs::create_directories(out / "cases", ec);
    if (ec) throw Error(ExitCode::output, (out / "cases").string() + ": cannot create: " + ec.message());

    preload_image_backend();  // OpenImageIO loads on a worker while the context comes up
    auto ctx = gl::create_context(o->context);
    runner::GlCaseRenderer renderer(*ctx);
    renderer.set_mesh_cache(mesh_cache_folder(s, "figures"));
    std::map<std::string, ImageF> images;
    for (const suite::FigureSpec& f : s.figures) {
      for (const auto& row : f.rows) {
        for (const std::string& name : row) {
          if (images.count(name)) continue;
          images[name] = renderer.render(*s.find(name));
          for (const std::string& w : renderer.mesh(s.find(name)->model).warnings) {
            std::printf("%s: warning: %s\n", name.c_str(), w.c_str());
          }
          write_image(output_file(out / "cases", name, ".png").string(), images[name]);
        }
      }
    }
    // Measured on the written PNG, read back as a display would get it.
    std::map<std::string, std::string> measured;
    for (const suite::FigureSpec& f : s.figures) {
      if (f.measure != "lightness") continue;
      for (const auto& row : f.rows) {
        for (const std::string& name : row) {
          if (measured.count(name)) continue;
          const std::vector<std::uint8_t> mask = runner::surface_pixels(renderer, *s.find(name), images[name]);
          const ImageF written = read_image((out / "cases" / (name + ".png")).string());
          measured[name] = runner::describe(runner::lightness_range(written, mask));
        }
      }
    }
    const auto label_of = [&](const suite::FigureSpec& f, const suite::CaseSpec& c) {
      std::string label = c.caption.empty() ? c.name : c.caption;
      if (!f.measure.empty()) label += "; " + measured[c.name];
      return label;
    };
    // The page's style is the report's (report::html_page, harness/report/report.css).
    std::string html = "<h1>" + report::escape_html(s.description.empty() ? s.name : s.description) +
                       "</h1>\n<p class=\"run\">Renderer: " +
                       report::escape_html(ctx->info().gl_renderer + ", " + ctx->info().gl_version) + "</p>\n";
    for (const suite::FigureSpec& f : s.figures) {
      std::vector<std::vector<runner::SheetCell>> rows;
      for (const auto& row : f.rows) {
        std::vector<runner::SheetCell> cells;
        for (const std::string& name : row) {
          const suite::CaseSpec* c = s.find(name);
          cells.push_back({&images[name], label_of(f, *c)});
        }
        rows.push_back(std::move(cells));
      }
      const std::string file = output_file("", f.name, ".png").string();
      ImageF sheet;
      try {
        sheet = runner::compose_sheet(f.title, f.caption, rows);
      } catch (const Error& e) {
        if (e.code() != ExitCode::unsupported) throw;
        throw Error(e.code(), "figure '" + f.name + "': " + e.what());  // over the sheet's caps
      }
      write_image((out / file).string(), sheet);
      std::printf("wrote %s\n", (out / file).string().c_str());
      html += "<h2>" + report::escape_html(f.title) + "</h2>\n<p>" + report::escape_html(f.caption) + "</p>\n";
      if (f.measure == "lightness") {
        html += "<p>Measured by gooch on each written PNG, decoded as an sRGB display shows it: CIE L* over the "
                "pixels that show the surface alone (fully covered, no edge line).</p>\n<ul>\n";
        for (const auto& row : f.rows) {
          for (const std::string& name : row) {
            html += "<li>" + report::escape_html(name + ": " + measured[name]) + "</li>\n";
          }
        }
        html += "</ul>\n";
      }
      html += "<img class=\"sheet\" src=\"" + report::escape_html(report::url_path(file)) + "\" alt=\"" +
              report::escape_html(f.title) +
              "\"/>\n<details><summary>Parameters of each case</summary>\n";
      for (const auto& row : f.rows) {
        for (const std::string& name : row) {
          html += "<h3>" + report::escape_html(name) + "</h3><table>\n";

          for (const auto& [k, v] : s.find(name)->describe()) {
            html += "<tr><td>" + report::escape_html(k) + "</td><td>" + report::escape_html(v) + "</td></tr>\n";
          }
          html += "</table>\n";
        }
      }
      html += "</details>\n";
    }
    write_text_atomically(out / "index.html", report::html_page(s.name + " figures", html));
    std::printf("figures: %s (%zu sheets, %zu cases)\n", (out / "index.html").string().c_str(), s.figures.size(),
                images.size());
    return 0;
  };
}

}  // namespace gooch::cli
