#include "raycert/fuzz/plot.h"

#include <fcntl.h>
#include <cerrno>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "raycert/core/error.h"
#include "raycert/scene/output_file.h"

namespace raycert::fuzz {

std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "''";
    else if (c == '\n') q += ' ';
    else q += c;
  }
  return q + "'";
}

std::string gp_lines(const std::vector<std::string>& lines) {
  std::string q = "\"";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i) q += "\\n";
    for (char c : lines[i]) {
      if (c == '"' || c == '\\') q += '\\';
      q += c == '\n' ? ' ' : c;
    }
  }
  return q + "\"";
}

bool gnuplot_available() {
  static const bool found = [] {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::stringstream ss(path);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty() && ::access((dir + "/gnuplot").c_str(), X_OK) == 0) return true;
    return false;
  }();
  return found;
}

namespace {

void write_file(const std::filesystem::path& p, const std::string& text) {
  OutputFile f(p.string(), {}, p.string());
  f.stream() << text;
  f.commit();
}

// Runs `gnuplot -e ASSIGN NAME.gp` in dir; returns "" or gnuplot's complaint.
std::string run_gnuplot(const std::filesystem::path& dir, const std::string& assign, const std::string& script) {
  // absolute: the child changes into dir before it opens the log
  const std::filesystem::path log = std::filesystem::absolute(dir / (script + ".log." + std::to_string(::getpid())));
  const pid_t pid = ::fork();
  if (pid < 0) return "cannot start gnuplot (fork failed)";
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::execlp("gnuplot", "gnuplot", "-e", assign.c_str(), script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  pid_t w;
  while ((w = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  std::string msg;
  if (w < 0) {
    msg = "cannot wait for gnuplot";
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    msg = ss.str().empty() ? "gnuplot failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"
                           : ss.str();
  }
  std::error_code ec;
  std::filesystem::remove(log, ec);
  return msg;
}

}  // namespace

bool draw(const Plot& p) {
  write_file(p.dir / (p.name + ".dat"), p.data);
  std::ostringstream gp;
  const std::string size = std::to_string(p.width) + "," + std::to_string(p.height);
  gp << "# raycert: " << p.what << "\n"
     << "# Redraw (and restyle) with: gnuplot " << p.name << ".gp, in this folder; it reads " << p.name
     << ".dat and writes " << p.name << ".png and " << p.name << ".svg\n"
     << "if (!exists(\"png\")) png = " << gp_quote(p.name + ".png") << "\n"
     << "if (!exists(\"svg\")) svg = " << gp_quote(p.name + ".svg") << "\n"
     << "set terminal pngcairo size " << size << " font 'DejaVu Sans,11' noenhanced\n"
     << "set output png\n"
     << p.commands << "\n"
     << "set terminal svg size " << size << " font 'DejaVu Sans,11' noenhanced dynamic background rgb 'white'\n"
     << "set output svg\n"
     << p.commands << "\n"  // again, not replot: replot redraws only the last panel of a multiplot
     << "unset output\n";
  write_file(p.dir / (p.name + ".gp"), gp.str());
  if (!gnuplot_available()) return false;
  // drawn to temporary names, renamed into place when gnuplot has finished both
  const std::string tag = ".tmp-" + std::to_string(::getpid());
  const std::string png_tmp = p.name + ".png" + tag, svg_tmp = p.name + ".svg" + tag;
  const std::string err = run_gnuplot(p.dir, "png=" + gp_quote(png_tmp) + "; svg=" + gp_quote(svg_tmp), p.name + ".gp");
  std::error_code ec;
  if (!err.empty()) {
    std::filesystem::remove(p.dir / png_tmp, ec);
    std::filesystem::remove(p.dir / svg_tmp, ec);
    throw InputError((p.dir / (p.name + ".gp")).string(), "gnuplot: " + err);
  }
  std::filesystem::rename(p.dir / png_tmp, p.dir / (p.name + ".png"));
  std::filesystem::rename(p.dir / svg_tmp, p.dir / (p.name + ".svg"));
  return true;
}

namespace {

const char* subject_colour(const std::string& subject) {
  if (subject == "fast") return "#d62728";
  if (subject == "robust") return "#ff7f0e";
  if (subject == "certified") return "#2ca02c";
  return "#1f77b4";
}

}  // namespace

std::vector<std::filesystem::path> write_histogram_plots(const Results& r, const std::filesystem::path& dir) {
  std::map<std::pair<std::string, std::string>, std::vector<const RunStats*>> groups;
  for (const RunStats& s : r.runs) groups[{s.family, s.generator}].push_back(&s);
  std::vector<std::filesystem::path> out;
  for (const auto& [key, runs] : groups) {
    bool any = false;
    for (const RunStats* s : runs) any = any || s->t_ulp.n > 0;
    if (!any) continue;
    // one block per subject: x = bits of error log2(1 + ulp) at each bin's lower edge, y =
    // the share of the subject's hits with at most that error
    std::ostringstream data, plot;
    data << "# " << key.first << ", " << key.second << ": per subject, bits of error in t (log2(1 + ulp)) and the "
         << "percentage of rays hit by both the subject and exact whose t is within that error\n";
    plot << "plot ";
    int block = 0;
    for (const RunStats* s : runs) {
      if (s->t_ulp.n == 0) continue;
      data << "# " << s->subject << " (" << s->t_ulp.n << " rays)\n";
      std::uint64_t below = 0;
      if (s->t_ulp.count[0] == 0) data << "0 0\n";
      for (int b = 0; b < UlpHistogram::bins; ++b) {
        if (s->t_ulp.count[std::size_t(b)] == 0) continue;
        below += s->t_ulp.count[std::size_t(b)];
        const double bits = std::log2(1.0 + double(UlpAxis::lower_edge(b)));
        data << bits << ' ' << 100.0 * double(below) / double(s->t_ulp.n) << "\n";
      }
      data << "64 100\n\n\n";
      plot << (block ? ", " : "") << "'" << "DATA" << "' index " << block << " using 1:2 with steps lw 2 lc rgb '"
           << subject_colour(s->subject) << "' title " << gp_quote(s->subject + " (" + std::to_string(s->t_ulp.n) + " hits)");
      ++block;
    }
    std::string name = key.first + "-" + key.second;
    for (char& ch : name)
      if (ch == ' ' || ch == '/') ch = '_';
    std::string cmd = plot.str();
    for (std::size_t at; (at = cmd.find("'DATA'")) != std::string::npos;) cmd.replace(at, 6, gp_quote(name + ".dat"));
    Plot p;
    p.dir = dir;
    p.name = name;
    p.what = "the error of t against exact, " + key.first + " under " + key.second + " rays";
    p.data = data.str();
    p.commands = "set title " + gp_quote(key.first + " — " + key.second + " rays: how far t is from the correctly rounded exact t") +
                 "\nset xlabel 'error in t, ulp (axis: bits of error, log2(1 + ulp))'\n"
                 "set ylabel 'hits with t within that error (%)'\n"
                 "set xrange [0:64]\nset yrange [0:102]\n"
                 "set xtics ('0' 0, '1' 1, '15' 4, '255' 8, '2^16' 16, '2^24' 24, '2^32' 32, '2^48' 48, '2^64' 64)\n"
                 "set ytics 0,10,100\nset grid xtics ytics lc rgb '#dddddd'\n"
                 "set key right bottom box opaque\n" +
                 cmd;
    if (draw(p)) out.push_back(dir / (name + ".png"));
  }
  return out;
}

}  // namespace raycert::fuzz
