// The JSON form's strict decoder (libs/core/include/setplay/core/json.hpp): any text, decoded as a
// document and as each single node kind. What decodes must encode to JSON that decodes
// to the same model, and a decoded document must survive the text printer and parser.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"

namespace {

template <class Node>
void check_node(const nlohmann::json& json) {
  const setplay::Result<Node> node = setplay::from_json<Node>(json);
  if (!node) return;
  const nlohmann::json encoded = setplay::to_json(*node);
  const setplay::Result<Node> again = setplay::from_json<Node>(encoded);
  setplay::fuzz::check(again.ok(), "to_json output does not decode",
                       encoded.dump() + "\n" + (again ? "" : setplay::describe(again.error())));
  setplay::fuzz::check(again && *again == *node, "from_json(to_json(x)) != x", encoded.dump());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Core's bounded reader, as `convert` uses it: any depth, any number, never a crash.
  const setplay::Result<nlohmann::json> parsed_json = setplay::parse_json_text(text);
  if (!parsed_json) return 0;
  const nlohmann::json& json = *parsed_json;

  check_node<setplay::Document>(json);
  check_node<setplay::Setplay>(json);
  check_node<setplay::Step>(json);
  check_node<setplay::Transition>(json);
  check_node<setplay::Directive>(json);
  check_node<setplay::Participant>(json);
  check_node<setplay::Action>(json);
  check_node<setplay::Condition>(json);
  check_node<setplay::Region>(json);
  check_node<setplay::Point>(json);
  check_node<setplay::PlayerRef>(json);

  const setplay::Result<setplay::Document> decoded = setplay::from_json<setplay::Document>(json);
  if (!decoded) return 0;
  const setplay::Document& document = *decoded;
  (void)setplay::validate(document);
  const std::string printed = setplay::print(document);
  const setplay::ParseResult parsed = setplay::parse(printed);
  setplay::fuzz::check(!setplay::has_errors(parsed.diagnostics), "a decoded document prints to text the parser rejects",
                       printed);
  setplay::fuzz::check(parsed.document == document, "parse(print(from_json(j))) != from_json(j)", printed);
  return 0;
}
