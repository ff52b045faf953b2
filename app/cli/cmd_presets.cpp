// `presets` and `preset NAME`.
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_presets_commands(CLI::App& app) {
  auto* list = app.add_subcommand("presets", "List the shipped gaits: name<TAB>description");
  list->callback([] {
    std::string out;
    for (const Gait& g : presets()) {
      out += g.name + "\t" + g.description + "\n";
    }
    write_output("-", out);
  });

  struct Options {
    std::string name, out;
  };
  auto opt = std::make_shared<Options>();
  auto* one = app.add_subcommand("preset", "Write a preset's gait file");
  one->add_option("NAME", opt->name, "Preset name (see `gaittrust presets`)")->required();
  one->add_option("--out", opt->out, "Output file (default: standard output)");
  one->callback([opt] {
    const auto gait = find_preset(opt->name);
    if (!gait) {
      std::string names;
      for (const Gait& g : presets()) {
        names += (names.empty() ? "" : ", ") + g.name;
      }
      throw InputError("NAME", "",
                       "expected a preset name (" + names + "), got '" + opt->name + "'");
    }
    write_output(opt->out, io::format_gait(*gait));
  });
}

}  // namespace gaittrust::cli
