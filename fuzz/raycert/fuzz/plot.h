// Pictures drawn by gnuplot (Debian's gnuplot-nox): every plot is a data file NAME.dat and a
// script NAME.gp left beside NAME.png and NAME.svg, so a user can restyle and redraw it
// (`cd DIR && gnuplot NAME.gp`). Each has a title, labelled axes with tick labels and a
// legend (DESIGN.md, Pictures). The files are written through temporary files and renamed
// into place; gnuplot draws to temporary names too. Without gnuplot the data and the
// scripts are still written and the command says how to draw them.
//
// The campaign's histograms: one plot per family × generator, for each subject the share
// of rays whose t is within x ulp of exact's, against x on a log scale of bits of error
// (log2(1 + ulp)): fast red, robust orange, certified green, a plug-in blue.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "raycert/fuzz/campaign.h"

namespace raycert::fuzz {

struct Plot {
  std::filesystem::path dir;
  std::string name;  // NAME.dat, NAME.gp, NAME.png, NAME.svg in dir
  std::string what;  // one line for the script's opening comment
  std::string data;  // the data file's text
  // gnuplot commands after the terminal is set: `set …` lines and `plot`s reading the data
  // file as 'NAME.dat'; the script runs them for the PNG terminal, then for the SVG one
  std::string commands;
  int width = 900, height = 520;
};

// Whether gnuplot can be run (found on PATH).
[[nodiscard]] bool gnuplot_available();

// Writes NAME.dat and NAME.gp and, when gnuplot is available, NAME.png and NAME.svg.
// Returns whether the pictures were drawn. Throws InputError naming a file it cannot
// write, or the script when gnuplot fails on it.
bool draw(const Plot& p);

// A string as a gnuplot single-quoted literal (a quote doubled).
[[nodiscard]] std::string gp_quote(const std::string& s);
// Lines as one gnuplot double-quoted literal, joined by "\n" (a title of two lines).
[[nodiscard]] std::string gp_lines(const std::vector<std::string>& lines);

// The histogram plots of a campaign (see above); returns the PNGs drawn (none without
// gnuplot: the data and scripts are still written).
std::vector<std::filesystem::path> write_histogram_plots(const Results& r, const std::filesystem::path& dir);

}  // namespace raycert::fuzz
