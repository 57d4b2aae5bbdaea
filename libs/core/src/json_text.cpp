// JSON text read within a depth bound (setplay/core/json.hpp, parse_json_text): the inputs of
// the CLI and the server, before json_decode.cpp reads the model from them.
#include "setplay/core/json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "setplay/core/vocabulary.hpp"
#include "setplay/support/json_pointer.hpp"
#include "text_rules.hpp"

namespace setplay {

using nlohmann::json;

namespace {

// ================================================================ JSON text
// Builds the tree the way nlohmann's own DOM parser does, from its (iterative) SAX
// events, but stops at the first bracket past the depth bound: a 20,000-deep input must
// be an error, not a tree that the next recursive walk overflows the stack on.
class BoundedTreeBuilder {
 public:
  BoundedTreeBuilder(json& root, std::size_t max_depth, Failure& error)
      : root_(root), max_depth_(max_depth), error_(error) {}

  bool null() { return place(json(nullptr)); }
  bool boolean(bool v) { return place(json(v)); }
  bool number_integer(json::number_integer_t v) { return place(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return place(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return place(json(v)); }
  bool string(json::string_t& v) { return place(json(std::move(v))); }
  bool binary(json::binary_t& v) { return place(json(std::move(v))); }

  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool key(json::string_t& k) {
    keys_.back() = k;
    slot_ = &(*stack_.back())[k];
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t, const std::string& token, const json::exception& e) {
    if (e.id == 406) {  // nlohmann's "number overflow": 1e999 and the like
      error_ = {"the number " + token + " does not fit in a double", path()};
      return false;
    }
    // nlohmann's message says where: "parse error at line 3, column 7: ..."
    const std::string what = e.what();
    const auto at = what.find("parse error");
    error_ = {"not valid JSON: " + (at == std::string::npos ? what : what.substr(at)), ""};
    return false;
  }

 private:
  bool place(json&& value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      last_ = &root_;
    } else if (stack_.back()->is_array()) {
      stack_.back()->push_back(std::move(value));
      last_ = &stack_.back()->back();
    } else {
      *slot_ = std::move(value);
      last_ = slot_;
    }
    return true;
  }
  bool open(json&& container) {
    if (stack_.size() >= max_depth_) {
      error_ = {"JSON nested deeper than " + std::to_string(max_depth_) + " levels", path()};
      return false;
    }
    place(std::move(container));
    stack_.push_back(last_);
    keys_.emplace_back();
    return true;
  }
  bool close() {
    stack_.pop_back();
    keys_.pop_back();
    return true;
  }
  // The JSON Pointer of the value being read now (not yet placed in its parent).
  std::string path() const {
    std::string out;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      out += '/';
      if (stack_[i]->is_array()) {
        const std::size_t size = stack_[i]->size();
        out += std::to_string(i + 1 < stack_.size() ? size - 1 : size);
      } else {
        append_pointer_token(out, keys_[i]);
      }
    }
    return out;
  }

  json& root_;
  std::size_t max_depth_;
  Failure& error_;
  std::vector<json*> stack_;        // the open containers, outermost first
  std::vector<std::string> keys_;   // the current key of each open object
  json* slot_ = nullptr;            // where the value after a key goes
  json* last_ = nullptr;
};


}  // namespace

Result<json> parse_json_text(std::string_view text, std::size_t max_depth) {
  json tree;
  Failure error;
  BoundedTreeBuilder builder(tree, max_depth, error);
  if (!json::sax_parse(text.begin(), text.end(), &builder)) return error;
  return tree;
}

}  // namespace setplay
