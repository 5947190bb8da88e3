#include "plot/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>

#include "cli_support.hpp"
#include "columba/error.hpp"

namespace columba::cli {

namespace {

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

GnuplotFigure::GnuplotFigure(std::filesystem::path folder, std::string name, int width, int height)
    : folder_(std::move(folder)), name_(std::move(name)), width_(width), height_(height) {
  std::filesystem::create_directories(folder_ / "gnuplot");
}

std::string GnuplotFigure::data_file(const std::string& suffix, const std::string& content) {
  const std::string file = name_ + "_" + suffix + ".dat";
  write_text(folder_ / "gnuplot" / file, content);
  return gnuplot_quote(file);
}

void GnuplotFigure::render() const {
  const std::string size = std::to_string(width_) + "," + std::to_string(height_);
  std::string text =
      "# " + name_ +
      ": written by `columba plot`. Redraw (in this folder): gnuplot -e \"fmt='svg'\" " + name_ +
      ".gp\n"
      "if (!exists('fmt')) fmt = 'png'\n"
      "if (fmt eq 'svg') {\n"
      "  set terminal svg size " +
      size +
      " dynamic font 'Sans,13' background '#ffffff'\n"
      "} else {\n"
      "  set terminal pngcairo size " +
      size +
      " font 'Sans,11' background '#ffffff'\n"
      "}\n"
      "set output " +
      gnuplot_quote("../" + name_) +
      ".'.'.fmt\n"
      "set termoption noenhanced\n" +
      script_.str();
  const auto scripts = folder_ / "gnuplot";
  write_text(scripts / (name_ + ".gp"), text);
  for (const char* format : {"png", "svg"}) {
    const std::string log = name_ + "." + format + ".log";
    const std::string command = "cd " + shell_quote(scripts.string()) + " && gnuplot -e \"fmt='" +
                                format + "'\" " + shell_quote(name_ + ".gp") + " 2> " +
                                shell_quote(log);
    const int status = std::system(command.c_str());
    const std::string messages = read_text(scripts / log);
    std::filesystem::remove(scripts / log);
    if (status != 0)
      throw Error("gnuplot failed on " + (scripts / (name_ + ".gp")).string() + ":\n" + messages);
  }
}

std::string gnuplot_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

std::string file_stem(const std::string& label) {
  std::string stem;
  for (const char c : label) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '.';
    stem += keep ? c : '_';
  }
  return stem;
}

std::string pipeline_colour(std::size_t index) {
  // Colour Brewer's Dark2, then a few more distinct ones: readable on white and on the terrain.
  static const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#1f78b4",
                                  "#e6ab02", "#a6761d", "#666666", "#000000"};
  return colours[index % (sizeof colours / sizeof colours[0])];
}

std::string data_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

void require_gnuplot() {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw usage_error("`columba plot` needs gnuplot on PATH (Debian: apt-get install gnuplot-nox)");
}

}  // namespace columba::cli
