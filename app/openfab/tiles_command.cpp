#include "app/openfab/tiles_command.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/output/png_encode.h"
#include "core/tiles/line_plot.h"
#include "core/tiles/tensile_bar_evaluation.h"
#include "core/tiles/tile_library.h"

namespace openfab::cli {
namespace {

namespace fs = std::filesystem;
using tiles::TilePattern;

void makeFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot create output folder: " + ec.message());
}

// All patterns of a level side by side, 8 per row; 3D patterns show their
// layers left to right. Hard = dark, soft = light.
void writePatternSheet(const std::vector<TilePattern>& level, const fs::path& path) {
  const TilePattern& first = level.front();
  const int cell = std::max(2, 48 / first.side), gap = 6;
  const int tileW = first.side * first.depth() * cell + (first.depth() - 1) * 2, tileH = first.side * cell;
  const int perRow = 8, rows = int((level.size() + perRow - 1) / perRow);
  output::PngFormat format;
  format.width = perRow * (tileW + gap) + gap;
  format.height = rows * (tileH + gap) + gap;
  format.channels = 1;
  const auto png = output::encodePng(format, [&](int py, std::uint8_t* out) {
    std::fill(out, out + format.width, 255);
    const int r = py / (tileH + gap), iy = py % (tileH + gap) - gap;
    if (iy < 0) return;
    for (int c = 0; c < perRow; ++c) {
      const std::size_t index = std::size_t(r) * perRow + c;
      if (index >= level.size()) break;
      const TilePattern& p = level[index];
      for (int ix = 0; ix < tileW; ++ix) {
        const int slice = ix / (p.side * cell + 2), within = ix % (p.side * cell + 2);
        if (within >= p.side * cell) continue;
        out[gap + c * (tileW + gap) + ix] = p.at(within / cell, iy / cell, slice) ? 40 : 215;
      }
    }
  });
  writeFileAtomically(path, png);
}

void runBuild(const tiles::LibraryOptions& options, const fs::path& out) {
  makeFolder(out);
  const tiles::TileLibrary lib = tiles::buildLibrary(options, [](int level, std::size_t n) {
    std::printf("level %d: %zu patterns\n", level, n);
    std::fflush(stdout);
  });
  lib.save(out / "library.json");
  std::ostringstream md, csv;
  md << "# Tile pattern library\n\n" << options.dimension << "D, level-0 tile " << options.side << ", levels 0.."
     << options.levels << ", E_soft " << options.soft << " Pa, E_hard " << options.hard << " Pa, Poisson "
     << options.poisson << ".\n\n";
  csv << "level,index,side,hard_fraction,modulus_pa\n";
  tiles::LinePlot plot{"Tile pattern moduli", "hard fraction", "Young's modulus (Pa)", true, {}};
  for (std::size_t n = 0; n < lib.levels.size(); ++n) {
    const auto& level = lib.levels[n];
    const std::string sheet = "patterns-level" + std::to_string(n) + ".png";
    writePatternSheet(level, out / sheet);
    md << "## Level " << n << " (" << level.size() << " patterns, tile " << level.front().side
       << ", composed moduli within their inputs' range: " << (lib.monotone[n] ? "yes" : "NO") << ")\n\n![](" << sheet
       << ")\n\n| # | hard fraction | modulus (Pa) |\n|---|---|---|\n";
    tiles::PlotSeries series{"level " + std::to_string(n), {}, {}};
    for (std::size_t i = 0; i < level.size(); ++i) {
      md << "| " << i << " | " << level[i].hardFraction() << " | " << level[i].modulus << " |\n";
      csv << n << ',' << i << ',' << level[i].side << ',' << level[i].hardFraction() << ',' << level[i].modulus << '\n';
      series.x.push_back(level[i].hardFraction());
      series.y.push_back(level[i].modulus);
    }
    md << "\n";
    plot.series.push_back(std::move(series));
  }
  md << "![](moduli.png)\n";
  plot.writePng(out / "moduli.png");
  writeFileAtomically(out / "moduli.csv", csv.str());
  writeFileAtomically(out / "report.md", md.str());
  std::printf("wrote %s (library.json, report.md, moduli.csv, moduli.png, pattern sheets)\n", out.string().c_str());
}

void runEvaluate(const tiles::EvaluationOptions& options, const fs::path& out) {
  makeFolder(out);
  std::ostringstream md, csv;
  nlohmann::json json = nlohmann::json::array();
  md << "# Tensile bar evaluation (paper §7, test case 1)\n\n6 x 50 x 2 mm bar, 0.5 mm elements (12 x 100 x 4), "
        "soft end clamped, load on the hard end. E_soft "
     << options.soft << " Pa, E_hard " << options.hard << " Pa, Poisson " << options.poisson << ".\n\n";
  csv << "gradient,method,hard_fraction,load_n,elongation_mm,relative_error\n";
  for (tiles::Gradient g : {tiles::Gradient::Linear, tiles::Gradient::Exponential}) {
    const tiles::GradientResult r = tiles::evaluateTensileBar(g, options);
    const std::string name = tiles::gradientName(g);
    md << "## " << name << " gradient\n\n| method | hard fraction |";
    for (double f : options.loads) md << " dl @ " << f << " N (mm) |";
    md << " error vs target |\n|---|---|";
    for (std::size_t i = 0; i <= options.loads.size(); ++i) md << "---|";
    md << "\n";
    tiles::LinePlot plot{"Elongation, " + name + " gradient", "load (N)", "elongation (mm, log)", true, {}};
    for (const tiles::MethodResult& m : r.methods) {
      md << "| " << m.method << " | " << m.hardFraction << " |";
      tiles::PlotSeries s{m.method, options.loads, {}};
      for (std::size_t i = 0; i < options.loads.size(); ++i) {
        md << ' ' << m.elongation[i] * 1e3 << " |";
        csv << name << ',' << m.method << ',' << m.hardFraction << ',' << options.loads[i] << ','
            << m.elongation[i] * 1e3 << ',' << m.relativeError << '\n';
        s.y.push_back(m.elongation[i] * 1e3);
      }
      md << ' ' << m.relativeError * 100 << " % |\n";
      plot.series.push_back(std::move(s));
      json.push_back({{"gradient", name}, {"method", m.method}, {"hardFraction", m.hardFraction},
                      {"loadsN", options.loads}, {"elongationM", m.elongation}, {"relativeError", m.relativeError}});
    }
    // The paper's expectations, checked on these numbers.
    auto err = [&](const std::string& method) {
      for (const auto& m : r.methods)
        if (m.method == method) return m.relativeError;
      return 1.0;
    };
    const double threshold = err("1x1 threshold");
    md << "\nPaper's expectations:\n\n";
    for (const char* side : {"2x2", "3x3"}) {
      const std::string s = side;
      const bool fsBeats = err(s + " Floyd-Steinberg") < threshold, tBeats = err(s + " tensile") < threshold;
      const bool tensileBest = err(s + " tensile") < err(s + " Floyd-Steinberg");
      md << "- " << s << " tiles with error diffusion beat the 1x1 threshold: FS " << (fsBeats ? "yes" : "NO")
         << ", tensile " << (tBeats ? "yes" : "NO") << "\n- " << s << " tensile diffusion beats Floyd-Steinberg: "
         << (tensileBest ? "yes" : "NO") << " (our along-load variant: "
         << (err(s + " tensile along load") < err(s + " Floyd-Steinberg") ? "yes" : "NO") << ")\n";
      std::printf("%s %s: threshold %.2f%%, FS %.2f%%, tensile %.2f%%, tensile along load %.2f%%\n", name.c_str(),
                  side, threshold * 100, err(s + " Floyd-Steinberg") * 100, err(s + " tensile") * 100,
                  err(s + " tensile along load") * 100);
    }
    md << "\n![](elongation-" << name << ".png)\n\n";
    plot.writePng(out / ("elongation-" + name + ".png"));
  }
  writeFileAtomically(out / "evaluation.md", md.str());
  writeFileAtomically(out / "evaluation.csv", csv.str());
  writeFileAtomically(out / "evaluation.json", json.dump(1));
  std::printf("wrote %s (evaluation.md, evaluation.csv, evaluation.json, elongation-*.png)\n", out.string().c_str());
}

}  // namespace

void addTilesCommand(CLI::App& app) {
  CLI::App* tilesCmd = app.add_subcommand("tiles", "Digital material design: tile pattern libraries (paper §4-7)");
  tilesCmd->require_subcommand(1);

  auto options = std::make_shared<tiles::LibraryOptions>();
  auto buildOut = std::make_shared<std::string>("tiles-library");
  CLI::App* build = tilesCmd->add_subcommand(
      "build", "Build an N-level tile library with FEA moduli; writes library.json and a report");
  build->add_option("--dimension", options->dimension, "2 (one-layer tiles) or 3 (cubic tiles)")
      ->check(CLI::IsMember({2, 3}))->capture_default_str();
  build->add_option("--size", options->side, "level-0 tile edge k (k x k or k x k x k)")
      ->check(CLI::Range(1, 4))->capture_default_str();
  build->add_option("--levels", options->levels, "highest level N to build")->check(CLI::Range(0, 3))->capture_default_str();
  build->add_option("--inputs", options->inputsPerLevel, "level N-1 patterns used to grow level N")
      ->check(CLI::Range(2, 64))->capture_default_str();
  build->add_option("--soft", options->soft, "soft material's Young's modulus, Pa")->capture_default_str();
  build->add_option("--hard", options->hard, "hard material's Young's modulus, Pa")->capture_default_str();
  build->add_option("--poisson", options->poisson, "Poisson ratio of both materials")
      ->check(CLI::Range(0.0, 0.49))->capture_default_str();
  build->add_option("-o,--out", *buildOut, "output folder")->capture_default_str();
  build->callback([options, buildOut] { runBuild(*options, *buildOut); });

  auto eval = std::make_shared<tiles::EvaluationOptions>();
  auto evalOut = std::make_shared<std::string>("tiles-evaluation");
  CLI::App* evaluate = tilesCmd->add_subcommand(
      "evaluate", "Paper §7 test case 1: tensile bar, linear and exponential gradients, table and plots");
  evaluate->add_option("--soft", eval->soft, "soft material's Young's modulus, Pa")->capture_default_str();
  evaluate->add_option("--hard", eval->hard, "hard material's Young's modulus, Pa")->capture_default_str();
  evaluate->add_option("--poisson", eval->poisson, "Poisson ratio of both materials")
      ->check(CLI::Range(0.0, 0.49))->capture_default_str();
  evaluate->add_option("--loads", eval->loads, "loads in N")->capture_default_str();
  evaluate->add_option("-o,--out", *evalOut, "output folder")->capture_default_str();
  evaluate->callback([eval, evalOut] { runEvaluate(*eval, *evalOut); });
}

}  // namespace openfab::cli
