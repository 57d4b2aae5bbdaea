// The smallest splices between two versions of a setplay (edit_splice.hpp).
#include "edit_splice.hpp"

#include <variant>

#include "printer_fragment.hpp"

namespace setplay::edit_detail {
namespace {

const std::vector<Comment>* comments_of(const Step& s) { return &s.comments; }
const std::vector<Comment>* comments_of(const Transition& t) { return &t.comments; }
template <class T>
const std::vector<Comment>* comments_of(const T&) {
  return nullptr;
}

bool has_comments(const auto& node) {
  const auto* c = comments_of(node);
  return c != nullptr && !c->empty();
}

// How the elements of a list are laid out: one per line, or one line with spaces.
enum class Layout { block, inline_ };

class Differ {
 public:
  Differ(std::string_view text, bool roles) : text_(text), roles_(roles) {}

  std::vector<Splice> take() { return std::move(out_); }

  // ------------------------------------------------------------------ the top
  void setplay(const Setplay& a, const Setplay& b) {
    if (a == b) return;
    const std::size_t mark = out_.size();
    const bool same_header = a.name == b.name && a.id == b.id && a.invertible == b.invertible &&
                             a.version == b.version && a.comment == b.comment &&
                             a.parameters == b.parameters && a.comments == b.comments &&
                             a.trailing_comments == b.trailing_comments;
    if (same_header && declarations(a.players, b.players) &&
        optional_node(a.abort_condition, b.abort_condition) &&
        list(a.steps, b.steps, Layout::block)) {
      return;
    }
    out_.resize(mark);
    replace(a.span, fragment::print_setplay_body(b));
  }

 private:
  // ---------------------------------------------------------------- helpers
  void replace(Span span, const std::string& fragment) {
    out_.push_back({span.begin, span.end, reindent(fragment, text_, span.begin)});
  }

  std::string print(const auto& node) const { return fragment::print(node, roles_); }

  // Reprints `b` over `a` unless only its children changed; then splices them.
  template <class T>
  void node(const T& a, const T& b) {
    if (a == b) return;
    const std::size_t mark = out_.size();
    if (descend(a, b)) return;
    out_.resize(mark);
    replace(a.span, print(b));
  }

  template <class Optional>  // std::optional or OptionalBox
  bool optional_node(const Optional& a, const Optional& b) {
    if (a.has_value() != b.has_value()) return false;
    if (a) node(*a, *b);
    return true;
  }

  bool boxed_region(const std::optional<Box<Region>>& a, const std::optional<Box<Region>>& b) {
    if (a.has_value() != b.has_value()) return false;
    if (a) node(**a, **b);
    return true;
  }

  // The blanks (and the line break) before `offset`, unless the line before ends in a
  // comment that the next text would then join.
  std::uint32_t cut_start(std::uint32_t offset) const {
    std::uint32_t from = offset;
    while (from > 0 && (text_[from - 1] == ' ' || text_[from - 1] == '\t')) --from;
    if (from > 0 && text_[from - 1] == '\n') {
      std::uint32_t line_end = from - 1;
      if (line_end > 0 && text_[line_end - 1] == '\r') --line_end;
      const std::size_t line_start = text_.rfind('\n', line_end == 0 ? 0 : line_end - 1);
      const std::size_t begin = line_start == std::string_view::npos ? 0 : line_start + 1;
      if (line_end == 0 || text_.substr(begin, line_end - begin).find(';') == std::string_view::npos)
        from = line_end;
    }
    return from;
  }

  std::string indentation_of_line(std::uint32_t offset) const {
    const std::size_t nl = offset == 0 ? std::string_view::npos : text_.rfind('\n', offset - 1);
    const std::size_t start = nl == std::string_view::npos ? 0 : nl + 1;
    std::size_t end = start;
    while (end < offset && (text_[end] == ' ' || text_[end] == '\t')) ++end;
    return std::string(text_.substr(start, end - start));
  }

  // What goes between two elements of a list whose element at `offset` is a neighbour.
  std::string separator(Layout layout, std::uint32_t offset) const {
    if (layout == Layout::inline_) return " ";
    std::string sep(1, '\n');
    sep += indentation_of_line(offset);
    return sep;
  }

  // Elements a[i] and b[j] paired in order, skipping a[skip_a] and b[skip_b] (npos:
  // none): each changed pair is spliced (or reprinted) where a[i] stands.
  template <class T, class Print>
  bool pairs(const std::vector<T>& a, const std::vector<T>& b, std::size_t skip_a,
             std::size_t skip_b, Print& print_one, bool descend_elements) {
    for (std::size_t i = 0, j = 0; i < a.size() && j < b.size(); ++i, ++j) {
      if (i == skip_a) ++i;
      if (j == skip_b) ++j;
      if (i >= a.size() || j >= b.size()) break;
      if (a[i] == b[j]) continue;
      const auto* ca = comments_of(a[i]);
      if (ca != nullptr && *ca != *comments_of(b[j])) return false;
      if (descend_elements)
        element(a[i], b[j]);
      else
        replace(a[i].span, print_one(b[j]));
    }
    return true;
  }

  // Where one element was added to (or cut from) `longer` to give `shorter`: the index
  // that leaves the most elements equal in order.
  template <class T>
  static std::size_t odd_one_out(const std::vector<T>& longer, const std::vector<T>& shorter) {
    const std::size_t n = longer.size();
    std::vector<std::size_t> before(n + 1, 0), after(n + 1, 0);
    for (std::size_t k = 0; k < shorter.size(); ++k)
      before[k + 1] = before[k] + (longer[k] == shorter[k] ? 1 : 0);
    for (std::size_t k = n; k-- > 1;)
      after[k - 1] = after[k] + (longer[k] == shorter[k - 1] ? 1 : 0);
    std::size_t best = 0, best_score = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t score = before[k] + after[k];
      if (k == 0 || score > best_score) best = k, best_score = score;
    }
    return best;
  }

  // Lists: the same length (element by element), or one element more or fewer.
  template <class T, class Print>
  bool list_with(const std::vector<T>& a, const std::vector<T>& b, Layout layout, Print&& print_one,
                 bool descend_elements) {
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    if (a.size() == b.size()) return pairs(a, b, none, none, print_one, descend_elements);
    if (b.empty() || a.empty()) return false;  // the parent writes or drops the list
    if (b.size() == a.size() + 1) {
      const std::size_t k = odd_one_out(b, a);
      const T& added = b[k];
      if (has_comments(added)) return false;
      if (k > 0) {
        const Span after = a[k - 1].span;
        const std::string sep = separator(layout, a[k - 1].span.begin);
        out_.push_back({after.end, after.end, sep + reindent(print_one(added), text_, after.begin)});
      } else {
        if (has_comments(a[0])) return false;
        const Span before = a[0].span;
        const std::string sep = separator(layout, before.begin);
        out_.push_back(
            {before.begin, before.begin, reindent(print_one(added), text_, before.begin) + sep});
      }
      return pairs(a, b, none, k, print_one, descend_elements);
    }
    if (a.size() == b.size() + 1) {
      const std::size_t k = odd_one_out(a, b);
      std::uint32_t start = a[k].span.begin;
      // Tested here, not through has_comments(): for a node kind without comments the
      // compiler then sees the branch is dead (GCC's -Wnonnull, under ASan's -O1).
      if (const auto* comments = comments_of(a[k]); comments != nullptr && !comments->empty()) {
        // Its comments go with it, when they lie between it and the element before.
        const std::uint32_t first = comments->front().span.begin;
        if (k == 0 || first < a[k - 1].span.end) return false;
        start = first;
      }
      out_.push_back({cut_start(start), a[k].span.end, {}});
      return pairs(a, b, k, none, print_one, descend_elements);
    }
    return false;
  }

  template <class T>
  bool list(const std::vector<T>& a, const std::vector<T>& b, Layout layout) {
    return list_with(a, b, layout, [&](const T& n) { return print(n); }, true);
  }

  // Roles in the setplay's :players are declarations: never written bare.
  bool declarations(const std::vector<PlayerRef>& a, const std::vector<PlayerRef>& b) {
    return list_with(a, b, Layout::inline_,
                     [](const PlayerRef& p) { return fragment::print_declaration(p); }, false);
  }

  template <class T>
  void element(const T& a, const T& b) {
    node(a, b);
  }

  // ------------------------------------------------------------ per node type
  // Whether `b` can be reached from `a` by changing child nodes only (and if so, does).
  bool descend(const PlayerRef&, const PlayerRef&) { return false; }

  bool descend(const Point& a, const Point& b) {
    if (a.value.index() != b.value.index()) return false;
    if (const auto* ra = std::get_if<PointRelative>(&a.value)) {
      const auto& rb = std::get<PointRelative>(b.value);
      if (!(ra->x == rb.x) || !(ra->y == rb.y)) return false;
      node(*ra->origin, *rb.origin);
      return true;
    }
    if (const auto* va = std::get_if<PointVariable>(&a.value)) {
      const auto& vb = std::get<PointVariable>(b.value);
      if (va->name != vb.name || va->value.has_value() != vb.value.has_value() || !va->value)
        return false;
      node(**va->value, **vb.value);
      return true;
    }
    if (const auto* pa = std::get_if<PointArithmetic>(&a.value)) {
      const auto& pb = std::get<PointArithmetic>(b.value);
      if (pa->op != pb.op) return false;
      node(*pa->lhs, *pb.lhs);
      node(*pa->rhs, *pb.rhs);
      return true;
    }
    if (const auto* oa = std::get_if<PointOfPlayer>(&a.value)) {
      node(oa->player, std::get<PointOfPlayer>(b.value).player);
      return true;
    }
    return false;
  }

  bool descend(const Region& a, const Region& b) {
    if (a.value.index() != b.value.index()) return false;
    if (const auto* pa = std::get_if<Point>(&a.value)) {
      // A point region and its point share the span: reprinting either is the same.
      return descend(*pa, std::get<Point>(b.value));
    }
    if (const auto* va = std::get_if<RegionVariable>(&a.value)) {
      const auto& vb = std::get<RegionVariable>(b.value);
      if (va->name != vb.name || va->value.has_value() != vb.value.has_value() || !va->value)
        return false;
      node(**va->value, **vb.value);
      return true;
    }
    if (const auto* aa = std::get_if<Arc>(&a.value)) {
      const auto& ab = std::get<Arc>(b.value);
      if (!(aa->radius_small == ab.radius_small) || !(aa->radius_large == ab.radius_large) ||
          !(aa->angle_begin == ab.angle_begin) || !(aa->angle_span == ab.angle_span))
        return false;
      node(aa->center, ab.center);
      return true;
    }
    if (const auto* ta = std::get_if<Triangle>(&a.value))
      return list(ta->points, std::get<Triangle>(b.value).points, Layout::inline_);
    if (const auto* ra = std::get_if<Rectangle>(&a.value))
      return list(ra->points, std::get<Rectangle>(b.value).points, Layout::inline_);
    return false;
  }

  bool descend(const Action& a, const Action& b) {
    if (a.kind != b.kind || a.name != b.name || a.type != b.type || !(a.value == b.value) ||
        !(a.objects == b.objects))
      return false;
    return boxed_region(a.region, b.region) && list(a.players, b.players, Layout::inline_) &&
           list(a.actions, b.actions, Layout::inline_);
  }

  bool descend(const Condition& a, const Condition& b) {
    if (a.kind != b.kind || a.name != b.name || a.min != b.min || a.max != b.max ||
        a.play_mode != b.play_mode || a.subject != b.subject || a.op != b.op ||
        a.operand != b.operand || a.type != b.type)
      return false;
    return list(a.players, b.players, Layout::inline_) &&
           list(a.to_players, b.to_players, Layout::inline_) && boxed_region(a.region, b.region) &&
           list(a.operands, b.operands, Layout::inline_);
  }

  bool descend(const Directive& a, const Directive& b) {
    if (a.forbid != b.forbid) return false;
    return list(a.players, b.players, Layout::inline_) && list(a.actions, b.actions, Layout::inline_);
  }

  bool descend(const Participant& a, const Participant& b) {
    if (a.at.has_value() != b.at.has_value()) return false;
    if (!a.at) return false;  // a bare role: the participant is its player
    node(a.player, b.player);
    node(*a.at, *b.at);
    return true;
  }

  bool descend(const Transition& a, const Transition& b) {
    if (a.kind != b.kind || a.next_step != b.next_step || a.comments != b.comments) return false;
    return optional_node(a.condition, b.condition) && list(a.directives, b.directives, Layout::block);
  }

  bool descend(const Step& a, const Step& b) {
    if (a.id != b.id || a.wait_time != b.wait_time || a.abort_time != b.abort_time ||
        a.comments != b.comments)
      return false;
    return list(a.participants, b.participants, Layout::inline_) &&
           optional_node(a.condition, b.condition) &&
           optional_node(a.lead_player, b.lead_player) &&
           list(a.transitions, b.transitions, Layout::block);
  }

  std::string_view text_;
  bool roles_;
  std::vector<Splice> out_;
};

}  // namespace

std::string reindent(std::string_view fragment, std::string_view text, std::uint32_t offset) {
  const std::size_t nl = offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
  const std::size_t start = nl == std::string_view::npos ? 0 : nl + 1;
  std::size_t end = start;
  while (end < offset && end < text.size() && (text[end] == ' ' || text[end] == '\t')) ++end;
  const std::string_view lead = text.substr(start, end - start);
  if (lead.empty()) return std::string(fragment);
  std::string out;
  out.reserve(fragment.size() + 64);
  for (char c : fragment) {
    out += c;
    if (c == '\n') out += lead;
  }
  return out;
}

std::vector<Splice> diff_setplay(std::string_view text, const Setplay& before,
                                 const Setplay& after, bool roles_as_declarations) {
  Differ differ(text, roles_as_declarations);
  differ.setplay(before, after);
  return differ.take();
}

}  // namespace setplay::edit_detail
