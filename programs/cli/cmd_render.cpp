// `setplay render FILE [--setplay NAME] [--step N] [--trace T.jsonl] [--profile P] [--zoom] -o OUT.svg`:
// a playbook figure of one setplay, all steps in a grid or one step alone.
#include <iostream>
#include <optional>
#include <utility>

#include "command.hpp"
#include "io.hpp"
#include "setplay/render/svg.hpp"
#include "source_file.hpp"

namespace setplay::cli {
namespace {

struct RenderArguments {
  std::string file;
  std::string setplay_name;
  int step = -1;
  std::string trace_file;
  std::string profile;  // empty: choose_profile()
  std::string output = "-";
  double width = 720;
  bool zoom = false;
};

int run_render(const RenderArguments& args) {
  auto source = load_source(args.file, std::cerr);
  if (!source) return exit_findings;
  const FieldProfile* profile = find_profile(choose_profile(*source, args.file, args.profile).name);
  if (has_errors(source->parsed.diagnostics)) {
    print_diagnostics(std::cerr, source->name, source->text, source->parsed.diagnostics);
    return exit_findings;
  }
  int status = exit_ok;
  const Setplay* chosen = choose_setplay(*source, args.setplay_name, status, std::cerr);
  if (!chosen) return status;

  render::RenderOptions options;
  options.field_pixels = args.width;
  options.zoom = args.zoom;
  if (args.step >= 0) options.step = static_cast<std::uint32_t>(args.step);
  std::optional<render::Trace> trace;
  if (!args.trace_file.empty()) {
    const Result<std::string> trace_text = read_input(args.trace_file);
    if (!trace_text) {
      std::cerr << "setplay render: " << trace_text.error().message << "\n";
      return exit_findings;
    }
    Result<render::Trace> parsed = render::parse_trace(*trace_text);
    if (!parsed) {
      std::cerr << args.trace_file << ": " << parsed.error().message << "\n";
      return exit_findings;
    }
    trace = std::move(parsed).value();
    options.trace = &*trace;
  }

  const auto rendered = render::render_svg(*chosen, *profile, options);
  if (!rendered.ok()) {
    std::cerr << source->name << ": " << rendered.error().message << "\n";
    return exit_findings;
  }
  return write_output(args.output, rendered->svg, "render") ? exit_ok : exit_findings;
}

const CommandRegistration render_command{Command{
    "render", "draw a setplay as an SVG playbook figure (field, players, moves, trace)", 60,
    [](CLI::App& app) -> std::function<int()> {
      auto args = std::make_shared<RenderArguments>();
      app.add_option("file", args->file, "setplay file (- for stdin)")->required();
      app.add_option("--setplay", args->setplay_name, "which setplay of the file (by name)");
      app.add_option("--step", args->step, "draw only this step id")->check(CLI::NonNegativeNumber);
      app.add_option("--trace", args->trace_file, "preview trace (JSON Lines) whose paths to draw");
      add_profile_option(app, args->profile);
      app.add_option("-o,--output", args->output, "output SVG file (- for stdout)")->capture_default_str();
      app.add_option("--width", args->width, "pixels of one field, goal line to goal line")
          ->check(CLI::Range(200.0, 4000.0))
          ->capture_default_str();
      app.add_flag("--zoom", args->zoom, "show only the part of the field where the setplay happens");
      return [args] { return run_render(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
