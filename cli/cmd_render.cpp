// `setplay render FILE [--setplay NAME] [--step N] [--trace T.jsonl] [--profile P] [--zoom] -o OUT.svg`:
// a playbook figure of one setplay, all steps in a grid or one step alone.
#include <fstream>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "render/svg.hpp"
#include "setplay/setplay.hpp"

namespace setplay::cli {
namespace {

bool read_whole_file(const std::string& path, std::string& text) {
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    text = buffer.str();
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return !in.bad();
}

struct RenderArguments {
  std::string file;
  std::string setplay_name;
  int step = -1;
  std::string trace_file;
  std::string profile = "rcss2d";
  std::string output = "-";
  double width = 720;
  bool zoom = false;
};

int run_render(const RenderArguments& args) {
  std::string text;
  if (!read_whole_file(args.file, text)) {
    std::cerr << "setplay render: cannot read " << args.file << "\n";
    return exit_findings;
  }
  const FieldProfile* profile = find_profile(args.profile);
  if (profile == nullptr) {
    std::cerr << "setplay render: unknown profile `" << args.profile << "` (known:";
    for (const auto& known : field_profiles()) std::cerr << ' ' << known.name;
    std::cerr << ")\n";
    return exit_usage;
  }
  const auto parsed = parse(text);
  const SourceMap source(text);
  const std::string shown = args.file == "-" ? "<stdin>" : args.file;
  if (has_errors(parsed.diagnostics)) {
    for (const auto& diagnostic : parsed.diagnostics)
      std::cerr << format_diagnostic(diagnostic, shown, source) << "\n";
    return exit_findings;
  }
  const auto& setplays = parsed.document.setplays;
  if (setplays.empty()) {
    std::cerr << shown << ": no setplay to render\n";
    return exit_findings;
  }
  const Setplay* chosen = nullptr;
  if (args.setplay_name.empty()) {
    if (setplays.size() > 1) {
      std::cerr << shown << " holds " << setplays.size() << " setplays; choose one with --setplay:";
      for (const auto& setplay : setplays) std::cerr << ' ' << setplay.name;
      std::cerr << "\n";
      return exit_usage;
    }
    chosen = &setplays.front();
  } else {
    for (const auto& setplay : setplays)
      if (setplay.name == args.setplay_name) chosen = &setplay;
    if (chosen == nullptr) {
      std::cerr << shown << ": no setplay named `" << args.setplay_name << "` (there are:";
      for (const auto& setplay : setplays) std::cerr << ' ' << setplay.name;
      std::cerr << ")\n";
      return exit_findings;
    }
  }

  render::RenderOptions options;
  options.field_pixels = args.width;
  options.zoom = args.zoom;
  if (args.step >= 0) options.step = static_cast<std::uint32_t>(args.step);
  render::Trace trace;
  if (!args.trace_file.empty()) {
    std::string trace_text;
    if (!read_whole_file(args.trace_file, trace_text)) {
      std::cerr << "setplay render: cannot read " << args.trace_file << "\n";
      return exit_findings;
    }
    std::string error;
    if (!render::parse_trace(trace_text, trace, error)) {
      std::cerr << args.trace_file << ": " << error << "\n";
      return exit_findings;
    }
    options.trace = &trace;
  }

  const auto rendered = render::render_svg(*chosen, *profile, options);
  if (!rendered.ok()) {
    std::cerr << shown << ": " << rendered.error << "\n";
    return exit_findings;
  }
  if (args.output == "-") {
    std::cout << rendered.svg;
    return exit_ok;
  }
  std::ofstream out(args.output, std::ios::binary | std::ios::trunc);
  out << rendered.svg;
  out.close();
  if (!out) {
    std::cerr << "setplay render: cannot write " << args.output << "\n";
    return exit_findings;
  }
  return exit_ok;
}

const CommandRegistration render_command{Command{
    "render", "draw a setplay as an SVG playbook figure (field, players, moves, trace)", 60,
    [](CLI::App& app) -> std::function<int()> {
      auto args = std::make_shared<RenderArguments>();
      app.add_option("file", args->file, "setplay file (- for stdin)")->required();
      app.add_option("--setplay", args->setplay_name, "which setplay of the file (by name)");
      app.add_option("--step", args->step, "draw only this step id")->check(CLI::NonNegativeNumber);
      app.add_option("--trace", args->trace_file, "preview trace (JSON Lines) whose paths to draw");
      app.add_option("--profile", args->profile, "field profile: rcss2d or msl")->capture_default_str();
      app.add_option("-o,--output", args->output, "output SVG file (- for stdout)")->capture_default_str();
      app.add_option("--width", args->width, "pixels of one field, goal line to goal line")
          ->check(CLI::Range(200.0, 4000.0))
          ->capture_default_str();
      app.add_flag("--zoom", args->zoom, "show only the part of the field where the setplay happens");
      return [args] { return run_render(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
