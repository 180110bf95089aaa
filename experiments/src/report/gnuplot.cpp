// The gnuplot driver of the report (gnuplot.hpp).
#include "gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "imitate/core/error.hpp"

namespace imitate::report {

namespace fs = std::filesystem;

namespace {

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

bool hasPngCairo() {
  FILE* p = ::popen("gnuplot -e 'set terminal' </dev/null 2>&1", "r");
  if (!p) return false;
  std::string out;
  char buf[4096];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out.find("pngcairo") != std::string::npos;
}

}  // namespace

std::string gpString(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

std::string gpDoubleQuoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '\n')
      out += "\\n";
    else if (ch == '"' || ch == '\\')
      out += std::string("\\") + ch;
    else
      out += ch;
  }
  return out + "\"";
}

bool gnuplotAvailable() {
  if (const char* e = std::getenv("IMITATE_NO_GNUPLOT"); e && *e && std::string(e) != "0")
    return false;
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

FigureMaker::FigureMaker(const std::string& dir, bool gnuplot)
    : dir_(fs::path(dir) / "figures"), gnuplot_(gnuplot) {
  fs::create_directories(dir_);
  if (gnuplot_) {
    pngcairo_ = hasPngCairo();
    std::ofstream(dir_ / "gnuplot.log", std::ios::trunc) << "";
  }
}

void FigureMaker::writeFile(const std::string& file, const std::string& content) const {
  std::ofstream out(dir_ / file, std::ios::trunc);
  out << content;
  if (!out) throw InputError((dir_ / file).string() + ": write failed");
}

std::string FigureMaker::preamble(const std::string& name, int w, int h) const {
  std::ostringstream s;
  s << "# " << name << ": written by `imitate report`. Edit freely; rerun in this folder with\n"
    << "#   gnuplot -e \"fmt='png'\" " << name << ".gp     (or fmt='svg')\n"
    << "if (!exists(\"fmt\")) fmt = 'png'\n"
    << "set encoding utf8\n"
    << "if (fmt eq 'svg') {\n"
    << "  set terminal svg size " << w << "," << h
    << " dynamic noenhanced font 'Sans,11' background rgb 'white'\n"
    << "  set output '" << name << ".svg'\n"
    << "} else {\n";
  if (pngcairo_)
    s << "  set terminal pngcairo size " << w << "," << h << " noenhanced font 'Sans,11'\n";
  else
    s << "  set terminal png size " << w << "," << h << " noenhanced\n";
  s << "  set output '" << name << ".png'\n"
    << "}\n"
    << "set datafile missing 'NaN'\n";
  return s.str();
}

std::string figureList(const std::vector<Figure>& figures, bool gnuplot) {
  std::ostringstream md;
  for (const auto& f : figures) {
    if (!f.skipped.empty()) {
      md << "- `" << f.name << "` skipped: " << f.skipped << ".\n\n";
      continue;
    }
    if (!gnuplot) continue;
    if (!f.rendered) {
      md << "- `" << f.name
         << "`: gnuplot failed (see `figures/gnuplot.log`; the script is `figures/" << f.name
         << ".gp`).\n\n";
      continue;
    }
    md << "![" << f.name << "](figures/" << f.name << ".png)\n\n*" << f.caption
       << "* (SVG: `figures/" << f.name << ".svg`)\n\n";
  }
  return md.str();
}

bool FigureMaker::render(const std::string& name, const std::string& script) const {
  writeFile(name + ".gp", script);
  if (!gnuplot_) return false;
  bool ok = true;
  for (const char* f : {"png", "svg"}) {
    const fs::path out = dir_ / (name + "." + f);
    std::error_code ec;
    fs::remove(out, ec);
    const std::string cmd = "cd " + shellQuote(dir_.string()) + " && gnuplot -e \"fmt='" + f +
                            "'\" " + shellQuote(name + ".gp") + " </dev/null >>gnuplot.log 2>&1";
    const int rc = std::system(cmd.c_str());
    ok = ok && rc == 0 && fs::exists(out) && fs::file_size(out) > 0;
  }
  return ok;
}

}  // namespace imitate::report
