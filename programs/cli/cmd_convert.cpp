// setplay convert --to json|setplay FILE: between the text form and the JSON form.
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "io.hpp"
#include "setplay/core/json.hpp"
#include "source_file.hpp"

namespace setplay::cli {
namespace {

struct ConvertOptions {
  std::string file;
  std::string to;
  std::string from = "auto";
  std::string output;
};

// JSON input is recognised by its first non-blank character.
bool looks_like_json(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && (text[first] == '{' || text[first] == '[');
}

bool read_document(const ConvertOptions& options, Document& document) {
  const Result<std::string> text = read_input(options.file);
  if (!text) {
    std::cerr << "setplay: " << text.error().message << '\n';
    return false;
  }
  const std::string name = display_name(options.file);
  const bool json_input = options.from == "json" || (options.from == "auto" && looks_like_json(*text));
  if (!json_input) {
    ParseResult parsed = parse(*text);
    if (has_errors(parsed.diagnostics)) {
      print_diagnostics(std::cerr, name, *text, parsed.diagnostics);
      return false;
    }
    document = std::move(parsed.document);
    return true;
  }
  // Depth-checked while the tree is built: a 20,000-deep input is an error, not a crash.
  Result<nlohmann::json> json = parse_json_text(*text);
  Result<Document> decoded = json ? from_json<Document>(*json) : Result<Document>(json.error());
  if (!decoded) {
    std::cerr << name << ": error: " << describe(decoded.error()) << '\n';
    return false;
  }
  document = std::move(decoded).value();
  return true;
}

int run_convert(const ConvertOptions& options) {
  Document document;
  if (!read_document(options, document)) return exit_findings;
  const std::string result = options.to == "json" ? to_json(document).dump(2) + "\n" : print(document);
  if (options.to == "setplay" && !reads_back(document, result)) {
    std::cerr << display_name(options.file)
              << ": error: the setplay text would not read back as the same document; "
                 "nothing written (please report this as a bug)\n";
    return exit_findings;
  }
  return write_output(options.output, result, "convert") ? exit_ok : exit_findings;
}

const CommandRegistration registration{{
    "convert", "convert between the setplay text form and its JSON form", 30,
    [](CLI::App& app) {
      auto options = std::make_shared<ConvertOptions>();
      app.add_option("--to", options->to, "target form")
          ->required()
          ->check(CLI::IsMember({"json", "setplay"}));
      app.add_option("--from", options->from, "source form (auto: JSON if it starts with '{')")
          ->check(CLI::IsMember({"auto", "json", "setplay"}))
          ->capture_default_str();
      app.add_option("-o,--output", options->output, "write here instead of stdout (atomically)");
      app.add_option("file", options->file, "input file ('-' reads stdin)")->required();
      app.footer("Exit status: 0 success, 1 invalid input, 2 usage.");
      return [options] { return run_convert(*options); };
    }}};

}  // namespace
}  // namespace setplay::cli
