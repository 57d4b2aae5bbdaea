// check_each: what `setplay check` reports for a text, a setplay at a time (setplay.hpp).
#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

#include "check_stream.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

// One file's findings in the order `check` writes them: the parser's (sorted stably by
// position) merged with the validator's, the parser's first at one place. The parser's
// come as it goes (parse_each), so a finding of the validator waits until the parser is
// past its position.
class FindingMerger {
 public:
  FindingMerger(Diagnostics& syntax, FindingEmitter emit) : syntax_(syntax), emit_(std::move(emit)) {}

  void add(Diagnostics& batch) {
    for (Diagnostic& d : batch) ready_.push_back(std::move(d));
  }
  // Every syntax problem still to come lies at or past `offset`.
  void parser_at(std::uint32_t offset) { drain(offset); }
  // add(batch) then parser_at(offset), writing what it can straight from the batch: a
  // setplay's findings mostly lie before the parser and go out at once, unmoved.
  void add_then_parser_at(Diagnostics& batch, std::uint32_t offset) {
    if (head_ != ready_.size()) {
      add(batch);
      return drain(offset);
    }
    std::size_t i = 0;
    for (; i < batch.size() && batch[i].span.begin < offset; ++i) {
      emit_syntax_through(batch[i].span.begin);
      emit_(batch[i]);
    }
    for (; i < batch.size(); ++i) ready_.push_back(std::move(batch[i]));
  }
  void finish() {
    drain(std::numeric_limits<std::uint64_t>::max());
    emit_syntax_through(std::numeric_limits<std::uint32_t>::max());
  }

 private:
  void drain(std::uint64_t bound) {
    while (head_ < ready_.size() && ready_[head_].span.begin < bound) {
      emit_syntax_through(ready_[head_].span.begin);
      emit_(ready_[head_++]);
    }
    if (head_ == ready_.size()) {
      ready_.clear();
      head_ = 0;
    }
  }
  // The syntax problems not yet written are kept in parse()'s order: those that came
  // since are sorted and merged behind the waiting ones, which came first. Every one
  // written lies before every one still to come, so this is parse()'s stable sort.
  void emit_syntax_through(std::uint32_t limit) {
    const auto by_position = [](const Diagnostic& a, const Diagnostic& b) {
      return a.span.begin < b.span.begin;
    };
    if (sorted_to_ != syntax_.size()) {  // few: the parser reports at most 1,000
      const auto at = [&](std::size_t i) { return syntax_.begin() + static_cast<std::ptrdiff_t>(i); };
      std::stable_sort(at(sorted_to_), syntax_.end(), by_position);
      std::inplace_merge(at(written_), at(sorted_to_), syntax_.end(), by_position);
      sorted_to_ = syntax_.size();
    }
    while (written_ < syntax_.size() && syntax_[written_].span.begin <= limit) emit_(syntax_[written_++]);
  }

  Diagnostics& syntax_;
  FindingEmitter emit_;
  std::size_t written_ = 0, sorted_to_ = 0;
  Diagnostics ready_;  // the validator's, in order, not yet written
  std::size_t head_ = 0;
};

bool same_findings(const Diagnostics& a, const Diagnostics& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Diagnostic& x, const Diagnostic& y) {
    return x.severity == y.severity && x.span.begin == y.span.begin && x.span.end == y.span.end &&
           x.code == y.code && x.message == y.message && x.hint == y.hint;
  });
}

}  // namespace

void check_each(std::string_view text, const FieldProfile* given, const FindingEmitter& emit) {
  Diagnostics syntax;
  FindingMerger merger(syntax, emit);
  SetplayValidator validator;
  ProfileInference inference;
  std::vector<const FieldProfile*> candidates =
      given != nullptr ? std::vector<const FieldProfile*>{given} : inference.candidates();
  std::vector<Diagnostics> batches;
  // Setplays checked while the profile was open whose findings depend on it, in order:
  // one batch per profile then, or one (profile nullptr) that holds under all.
  std::deque<std::vector<std::pair<const FieldProfile*, Diagnostics>>> waiting;
  const auto settle = [&](const FieldProfile& profile) {
    for (auto& entry : waiting)
      for (auto& [for_profile, batch] : entry)
        if (for_profile == nullptr || for_profile == &profile) merger.add(batch);
    waiting.clear();
  };
  parse_each(text, {}, syntax, [&](Setplay& setplay, std::uint32_t next_offset) {
    if (candidates.size() > 1) {
      inference.add(setplay);
      candidates = inference.candidates();
    }
    batches.resize(candidates.size());
    const bool same = validator.check(setplay, candidates, batches) ||
                      std::all_of(batches.begin() + 1, batches.end(),
                                  [&](const Diagnostics& b) { return same_findings(b, batches.front()); });
    if (candidates.size() == 1) {
      settle(*candidates.front());
      merger.add_then_parser_at(batches.front(), next_offset);
    } else if (same && waiting.empty()) {
      merger.add_then_parser_at(batches.front(), next_offset);
    } else {
      auto& entry = waiting.emplace_back();
      if (same) entry.emplace_back(nullptr, std::move(batches.front()));
      else
        for (std::size_t i = 0; i < candidates.size(); ++i) entry.emplace_back(candidates[i], std::move(batches[i]));
      merger.parser_at(next_offset);
    }
  });
  settle(inference.result());
  merger.finish();
}

}  // namespace setplay
