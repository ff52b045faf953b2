// `plot --csv F --x COL --y COL [--series COL] [--panel COL ...] [--where COL=VALUE ...]
//  [--label VALUE=TEXT ...] [--dodge F] [--columns N] [--title T] [--x-label L] [--y-label L]
//  [--size WxH] --out F.png`: an x/y figure of a CSV table (docs/cli.md), without a display.
// Rows with the same panel, series and x are one point: their mean, with an error bar of their
// sample standard deviation when there are two or more.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/text_file.hpp>
#include <gaittrust/render/xy_figure.hpp>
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

}  // namespace

void add_plot_command(CLI::App& app) {
  struct Options {
    std::string csv, out, x, y, series, title, x_label, y_label, size = "1200x800";
    std::vector<std::string> panels, where, labels;
    double dodge = 0.0;
    int columns = 2;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("plot", "Draw an x/y figure of a CSV table as a PNG");
  cmd->add_option("--csv", opt->csv, "CSV file with a header line")->required();
  cmd->add_option("--x", opt->x, "Column of the x values")->required();
  cmd->add_option("--y", opt->y, "Column of the y values (rows with it empty are left out)")
      ->required();
  cmd->add_option("--series", opt->series, "Column whose values make the series (one colour each)");
  cmd->add_option("--panel", opt->panels, "Column(s) whose values make the panels")->delimiter(',');
  cmd->add_option("--where", opt->where, "Only rows with COL=VALUE (repeatable)");
  cmd->add_option("--label", opt->labels, "Legend text of a series: VALUE=TEXT (repeatable)");
  cmd->add_option("--dodge", opt->dodge,
                  "Shift series apart by this share of the x range (0..0.2, default 0)");
  cmd->add_option("--columns", opt->columns, "Panels per row (1..8, default 2)");
  cmd->add_option("--title", opt->title, "Title line");
  cmd->add_option("--x-label", opt->x_label, "x axis label (default: the column)");
  cmd->add_option("--y-label", opt->y_label, "y axis label (default: the column)");
  cmd->add_option("--size", opt->size, "WIDTHxHEIGHT (default 1200x800)");
  cmd->add_option("--out", opt->out, "PNG file to write")->required();
  cmd->callback([opt] {
    render::XyFigureInput fig;
    parse_size(opt->size, &fig.width, &fig.height);
    check_number_option("--dodge", opt->dodge, 0.0, 0.2);
    check_int_option("--columns", opt->columns, 1, 8);
    std::vector<std::pair<std::string, std::string>> where;
    for (const auto& w : opt->where) {
      where.push_back(split_assignment("--where", w));
    }
    std::map<std::string, std::string> labels;
    for (const auto& l : opt->labels) {
      labels.insert(split_assignment("--label", l));
    }
    const Table t = read_table(opt->csv);
    const std::size_t xc = t.column("--x", opt->x, opt->csv);
    const std::size_t yc = t.column("--y", opt->y, opt->csv);
    const bool by_series = !opt->series.empty();
    const std::size_t sc = by_series ? t.column("--series", opt->series, opt->csv) : 0;
    std::vector<std::size_t> pc;
    for (const auto& p : opt->panels) {
      pc.push_back(t.column("--panel", p, opt->csv));
    }
    std::vector<std::pair<std::size_t, std::string>> wc;
    for (const auto& [k, v] : where) {
      wc.emplace_back(t.column("--where", k, opt->csv), v);
    }
    // Panels and series in the order they first appear in the file.
    std::vector<std::string> panel_keys, series_keys;
    std::map<std::string, std::string> panel_titles;
    // (panel, series, x) -> the y values
    std::map<std::tuple<std::size_t, std::size_t, double>, std::vector<double>> groups;
    auto index_of = [](std::vector<std::string>& keys, const std::string& k) {
      const auto it = std::find(keys.begin(), keys.end(), k);
      if (it != keys.end()) {
        return static_cast<std::size_t>(it - keys.begin());
      }
      keys.push_back(k);
      return keys.size() - 1;
    };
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
        ptitle += (i ? ", " : "") + opt->panels[i] + " " + row[pc[i]];
      }
      const std::size_t p = index_of(panel_keys, pkey);
      panel_titles[pkey] = ptitle;
      const std::size_t s = index_of(series_keys, by_series ? row[sc] : opt->y);
      const double x = parse_cell(row[xc], opt->csv, t.line[r], opt->x);
      groups[{p, s, x}].push_back(parse_cell(row[yc], opt->csv, t.line[r], opt->y));
    }
    if (groups.empty()) {
      throw InputError(opt->csv, "",
                       "expected at least one row with a '" + opt->y + "' value" +
                           (wc.empty() ? "" : " and the --where values"));
    }
    for (const auto& key : panel_keys) {
      render::XyPanel panel;
      panel.title = panel_titles[key];
      for (const auto& s : series_keys) {
        const auto l = labels.find(s);
        panel.series.push_back({l == labels.end() ? s : l->second, {}});
      }
      fig.panels.push_back(std::move(panel));
    }
    for (const auto& [key, ys] : groups) {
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
    fig.title = opt->title;
    fig.x_label = opt->x_label.empty() ? opt->x : opt->x_label;
    fig.y_label = opt->y_label.empty() ? opt->y : opt->y_label;
    fig.columns = opt->columns;
    fig.dodge = opt->dodge;
    const auto png = render::encode_png(render::render_xy_figure(fig));
    io::write_file_atomically(
        opt->out, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  });
}

}  // namespace gaittrust::cli
