#pragma once
// One figure of `columba plot`: NAME.png (pngcairo) and NAME.svg in the output folder, drawn by a
// gnuplot script kept with its data files in the folder's gnuplot/ subfolder, so that a figure can
// be restyled and redrawn by hand (there: `gnuplot -e "fmt='svg'" NAME.gp`).

#include <cstddef>
#include <filesystem>
#include <sstream>
#include <string>

namespace columba::cli {

class GnuplotFigure {
 public:
  // name: the file stem (NAME.gp, NAME.png, NAME.svg); width x height in pixels.
  GnuplotFigure(std::filesystem::path folder, std::string name, int width, int height);

  // The script after the terminal set-up; data files are referred to by data_file().
  std::ostream& script() { return script_; }
  // Creates gnuplot/NAME_SUFFIX.dat and returns its name as the script refers to it, quoted.
  std::string data_file(const std::string& suffix, const std::string& content);

  // Writes gnuplot/NAME.gp and runs gnuplot for PNG and SVG; a failure names the script and quotes
  // gnuplot's messages.
  void render() const;

 private:
  std::filesystem::path folder_;
  std::string name_;
  int width_, height_;
  std::ostringstream script_;
};

// A gnuplot string literal: single-quoted, quotes doubled.
std::string gnuplot_quote(const std::string& text);
// A label as a file name part: letters, digits, '-' and '.' kept, everything else '_'.
std::string file_stem(const std::string& label);
// The colour of the pipeline with this index, the same in every figure ("#1b9e77").
std::string pipeline_colour(std::size_t index);
// A number for a data file, with enough digits to place a point exactly.
std::string data_number(double value);
// Throws a usage error naming the Debian package when gnuplot is not on PATH.
void require_gnuplot();

}  // namespace columba::cli
