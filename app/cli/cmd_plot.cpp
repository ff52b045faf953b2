// `plot --csv F --x COL --y COL [--series COL] [--panel COL ...] [--where COL=VALUE ...]
//  [--label VALUE=TEXT ...] [--dodge F] [--columns N] [--title T] [--x-label L] [--y-label L]
//  [--size WxH] --out F.png`: an x/y figure of a CSV table (docs/cli.md), without a display.
// Rows with the same panel, series and x are one point: their mean, with an error bar of their
// sample standard deviation when there are two or more.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/render/xy_figure.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') {
    cells.emplace_back();
  }
  return cells;
}

// "KEY=VALUE" of a repeated option; InputError naming the option otherwise.
std::pair<std::string, std::string> split_assignment(const std::string& option,
                                                     const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(option, "", "expected KEY=VALUE, got '" + text + "'");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line;  // each row's line in the file

  std::size_t column(const std::string& option, const std::string& name,
                     const std::string& file) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) {
        return i;
      }
    }
    std::string names;
    for (const auto& h : header) {
      names += (names.empty() ? "" : ", ") + h;
    }
    throw InputError(option, "",
                     "expected a column of " + file + " (" + names + "), got '" + name + "'");
  }
};

Table read_table(const std::string& path) {
  std::istringstream in(io::read_text_file(path, io::kTableMaxBytes));
  Table t;
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    if (!text.empty() && text.back() == '\r') {
      text.pop_back();
    }
    if (text.empty()) {
      continue;
    }
    auto cells = split_csv_line(text);
    if (t.header.empty()) {
      t.header = std::move(cells);
      continue;
    }
    if (cells.size() != t.header.size()) {
      throw InputError(path, "line " + std::to_string(n),
                       "expected " + std::to_string(t.header.size()) +
                           " cells as in the header, got " + std::to_string(cells.size()));
    }
    t.rows.push_back(std::move(cells));
    t.line.push_back(n);
  }
  if (t.header.empty()) {
    throw InputError(path, "line 1", "expected a header line of column names, got an empty file");
  }
  return t;
}

double parse_cell(const std::string& cell, const std::string& path, int line,
                  const std::string& column) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size() || !std::isfinite(v)) {
    throw InputError(path, "line " + std::to_string(line),
                     "expected a number in column '" + column + "', got '" + cell + "'");
  }
  return v;
}

struct PlotOptions {
  std::string csv, out, x, y, series, title, x_label, y_label, size = "1200x800";
  std::vector<std::string> panels, where, labels;
  double dodge = 0.0;
  int columns = 2;
};

void add_plot_options(CLI::App& cmd, PlotOptions& o) {
  cmd.add_option("--csv", o.csv, "CSV file with a header line")->required();
  cmd.add_option("--x", o.x, "Column of the x values")->required();
  cmd.add_option("--y", o.y, "Column of the y values (rows with it empty are left out)")
      ->required();
  cmd.add_option("--series", o.series, "Column whose values make the series (one colour each)");
  cmd.add_option("--panel", o.panels, "Column(s) whose values make the panels")->delimiter(',');
  cmd.add_option("--where", o.where, "Only rows with COL=VALUE (repeatable)");
  cmd.add_option("--label", o.labels, "Legend text of a series: VALUE=TEXT (repeatable)");
  cmd.add_option("--dodge", o.dodge,
                 "Shift series apart by this share of the x range (0..0.2, default 0)");
  cmd.add_option("--columns", o.columns, "Panels per row (1..8, default 2)");
  cmd.add_option("--title", o.title, "Title line");
  cmd.add_option("--x-label", o.x_label, "x axis label (default: the column)");
  cmd.add_option("--y-label", o.y_label, "y axis label (default: the column)");
  cmd.add_option("--size", o.size, "WIDTHxHEIGHT (default 1200x800)");
  cmd.add_option("--out", o.out, "PNG file to write (-: standard output)")->required();
}

// The kept rows by point: panels and series in the order they first appear in the file.
struct PlotGroups {
  std::vector<std::string> panel_keys, series_keys;
  std::map<std::string, std::string> panel_titles;
  // (panel, series, x) -> the y values
  std::map<std::tuple<std::size_t, std::size_t, double>, std::vector<double>> groups;
};

std::size_t index_of(std::vector<std::string>& keys, const std::string& k) {
  const auto it = std::find(keys.begin(), keys.end(), k);
  if (it != keys.end()) {
    return static_cast<std::size_t>(it - keys.begin());
  }
  keys.push_back(k);
  return keys.size() - 1;
}

PlotGroups group_rows(const PlotOptions& o, const Table& t,
                      const std::vector<std::pair<std::string, std::string>>& where) {
  const std::size_t xc = t.column("--x", o.x, o.csv);
  const std::size_t yc = t.column("--y", o.y, o.csv);
  const bool by_series = !o.series.empty();
  const std::size_t sc = by_series ? t.column("--series", o.series, o.csv) : 0;
  std::vector<std::size_t> pc;
  for (const auto& p : o.panels) {
    pc.push_back(t.column("--panel", p, o.csv));
  }
  std::vector<std::pair<std::size_t, std::string>> wc;
  for (const auto& [k, v] : where) {
    wc.emplace_back(t.column("--where", k, o.csv), v);
  }
  PlotGroups g;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    bool keep = !row[yc].empty();
    for (const auto& [c, v] : wc) {
      keep = keep && row[c] == v;
    }
    if (!keep) {
      continue;
    }
    std::string pkey, ptitle;
    for (std::size_t i = 0; i < pc.size(); ++i) {
      pkey += (i ? "\x1f" : "") + row[pc[i]];
      ptitle += (i ? ", " : "") + o.panels[i] + " " + row[pc[i]];
    }
    const std::size_t p = index_of(g.panel_keys, pkey);
    g.panel_titles[pkey] = ptitle;
    const std::size_t s = index_of(g.series_keys, by_series ? row[sc] : o.y);
    const double x = parse_cell(row[xc], o.csv, t.line[r], o.x);
    g.groups[{p, s, x}].push_back(parse_cell(row[yc], o.csv, t.line[r], o.y));
  }
  if (g.groups.empty()) {
    throw InputError(o.csv, "",
                     "expected at least one row with a '" + o.y + "' value" +
                         (wc.empty() ? "" : " and the --where values"));
  }
  return g;
}

// One panel per panel key, one series per series key, one point (mean, sd) per group.
void add_panels(const PlotGroups& g, const std::map<std::string, std::string>& labels,
                render::XyFigureInput& fig) {
  for (const auto& key : g.panel_keys) {
    render::XyPanel panel;
    panel.title = g.panel_titles.at(key);
    for (const auto& s : g.series_keys) {
      const auto l = labels.find(s);
      panel.series.push_back({l == labels.end() ? s : l->second, {}});
    }
    fig.panels.push_back(std::move(panel));
  }
  for (const auto& [key, ys] : g.groups) {
    const auto& [p, s, x] = key;
    double mean = 0;
    for (double y : ys) {
      mean += y;
    }
    mean /= static_cast<double>(ys.size());
    double sd = 0;
    if (ys.size() > 1) {
      for (double y : ys) {
        sd += (y - mean) * (y - mean);
      }
      sd = std::sqrt(sd / static_cast<double>(ys.size() - 1));
    }
    fig.panels[p].series[s].points.push_back({x, mean, sd});
  }
}

void run_plot(const PlotOptions& o) {
  check_png_output("--out", o.out);
  render::XyFigureInput fig;
  parse_size(o.size, &fig.width, &fig.height);
  check_number_option("--dodge", o.dodge, 0.0, 0.2);
  check_int_option("--columns", o.columns, 1, 8);
  std::vector<std::pair<std::string, std::string>> where;
  for (const auto& w : o.where) {
    where.push_back(split_assignment("--where", w));
  }
  std::map<std::string, std::string> labels;
  for (const auto& l : o.labels) {
    labels.insert(split_assignment("--label", l));
  }
  add_panels(group_rows(o, read_table(o.csv), where), labels, fig);
  fig.title = o.title;
  fig.x_label = o.x_label.empty() ? o.x : o.x_label;
  fig.y_label = o.y_label.empty() ? o.y : o.y_label;
  fig.columns = o.columns;
  fig.dodge = o.dodge;
  write_png_output(o.out, render::encode_png(render::render_xy_figure(fig)));
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto opt = std::make_shared<PlotOptions>();
  auto* cmd = app.add_subcommand("plot", "Draw an x/y figure of a CSV table as a PNG");
  add_plot_options(*cmd, *opt);
  cmd->callback([opt] { run_plot(*opt); });
}

}  // namespace gaittrust::cli
