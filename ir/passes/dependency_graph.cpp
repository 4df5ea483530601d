#include "ir/passes/dependency_graph.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <unordered_map>

#include <fmt/format.h>

#include "ir/passes/expressions.h"
#include "ir/passes/names.h"
#include "ir/passes/notes.h"

namespace zebc::ir {
namespace {

// A constraint's position in its key posture's list (before reordering):
// the graph's nodes, dense where constraint ids are not.
using Position = Index<struct PositionTag>;
template <class T>
using PerPosition = IndexedVector<PositionTag, T>;

// One key posture's graph, with constraints addressed by their position.
struct PostureGraph {
  PerPosition<ConstraintId> ids;
  std::unordered_map<ConstraintId, Position> position;
  std::map<std::string, Position> determiner;  // value read -> position of C2
  // The positions each depends on, distinct, sorted; and for each, the
  // value read (for the cycle's notes; "" for a TargetOf already there).
  PerPosition<std::vector<Position>> reads;
  PerPosition<std::map<Position, std::string>> read_what;
};

// The value a node reads, as a key of PostureGraph::determiner.
std::optional<std::string> read_key(const Expr& e) {
  if (auto* s = std::get_if<SiteValue>(&e.node)) return describe(s->site);
  if (auto* v = std::get_if<BoneVectorValue>(&e.node)) return describe(v->vector);
  return std::nullopt;
}

PostureGraph build_graph(const Sign& sign, const KeyPosture& kp) {
  PostureGraph g;
  for (ConstraintId id : kp.constraints)
    if (sign.constraints.contains(id) && !g.position.count(id)) g.position[id] = g.ids.push_back(id);
  for (Position p : g.ids.ids()) {
    const Constraint& c = sign.constraint(g.ids[p]);
    if (c.kind == ConstraintKind::OrientPerp) continue;
    g.determiner.emplace(subject_key(c.subject), p);  // emplace keeps the first
  }
  g.reads.assign(g.ids.size(), {});
  g.read_what.assign(g.ids.size(), {});
  for (Position p : g.ids.ids()) {
    const Constraint& c = sign.constraint(g.ids[p]);
    auto& what = g.read_what[p];
    for_each_node(sign, c.target, [&](ExprId, const Expr& e) {
      if (auto key = read_key(e)) {
        if (auto it = g.determiner.find(*key); it != g.determiner.end()) what.emplace(it->second, *key);
      } else if (auto* t = std::get_if<TargetOf>(&e.node)) {
        if (auto it = g.position.find(t->constraint); it != g.position.end()) what.emplace(it->second, "");
      }
    });
    // An earlier run's dependencies (a folded orientation leaves no node).
    for (ConstraintId d : c.depends_on)
      if (auto it = g.position.find(d); it != g.position.end()) what.emplace(it->second, "");
    for (const auto& [q, key] : what) g.reads[p].push_back(q);
  }
  return g;
}

// Kahn's algorithm from the nodes of out-degree 0; ties by position.
std::vector<Position> topological_order(const PostureGraph& g) {
  const std::size_t n = g.ids.size();
  PerPosition<std::size_t> pending(n);
  PerPosition<std::vector<Position>> readers(n);
  for (Position p : g.ids.ids()) {
    pending[p] = g.reads[p].size();
    for (Position q : g.reads[p]) readers[q].push_back(p);
  }
  std::priority_queue<Position, std::vector<Position>, std::greater<>> ready;
  for (Position p : g.ids.ids())
    if (pending[p] == 0) ready.push(p);
  std::vector<Position> order;
  while (!ready.empty()) {
    Position p = ready.top();
    ready.pop();
    order.push_back(p);
    for (Position r : readers[p])
      if (--pending[r] == 0) ready.push(r);
  }
  return order;
}

// Strongly connected components of the nodes Kahn could not order
// (Tarjan's algorithm, iterative: a generated chain may be long). Returns the
// cycles: components of several nodes, or of one node that reads itself;
// each sorted by position, the list sorted by first position.
std::vector<std::vector<Position>> find_cycles(const PostureGraph& g, const PerPosition<bool>& ordered) {
  constexpr std::size_t kUnvisited = std::numeric_limits<std::size_t>::max();
  const std::size_t n = g.ids.size();
  PerPosition<std::size_t> index(n, kUnvisited), low(n, 0);
  PerPosition<bool> on_stack(n, false);
  std::vector<Position> stack;
  std::vector<std::vector<Position>> cycles;
  std::size_t counter = 0;
  struct Frame {
    Position node;
    std::size_t next_edge;
  };
  for (Position root : g.ids.ids()) {
    if (ordered[root] || index[root] != kUnvisited) continue;
    std::vector<Frame> frames{{root, 0}};
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!frames.empty()) {
      Frame& f = frames.back();
      const auto& edges = g.reads[f.node];
      if (f.next_edge < edges.size()) {
        Position w = edges[f.next_edge++];
        if (ordered[w]) continue;
        if (index[w] == kUnvisited) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          frames.push_back({w, 0});
        } else if (on_stack[w]) {
          low[f.node] = std::min(low[f.node], index[w]);
        }
        continue;
      }
      Position v = f.node;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().node] = std::min(low[frames.back().node], low[v]);
      if (low[v] != index[v]) continue;
      std::vector<Position> component;
      Position w;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = false;
        component.push_back(w);
      } while (w != v);
      bool self_loop = std::binary_search(g.reads[v].begin(), g.reads[v].end(), v);
      if (component.size() > 1 || self_loop) {
        std::sort(component.begin(), component.end());
        cycles.push_back(std::move(component));
      }
    }
  }
  std::sort(cycles.begin(), cycles.end());
  return cycles;
}

diag::Diagnostic report_cycle(const Sign& sign, std::size_t k, const PostureGraph& g,
                              const std::vector<Position>& members) {
  std::set<Position> in_cycle(members.begin(), members.end());
  std::string list;
  constexpr std::size_t kNamed = 5;
  for (std::size_t i = 0; i < members.size() && i < kNamed; ++i)
    list += (i ? ", `" : "`") + describe(sign.constraint(g.ids[members[i]])) + "`";
  if (members.size() > kNamed) list += diag::msg::AndMore(members.size() - kNamed);
  const Constraint& first = sign.constraint(g.ids[members.front()]);
  const auto at = first.range.valid() ? std::optional<SourceRange>(first.range) : std::nullopt;
  auto d = members.size() == 1 ? diag::msg::CycleThroughItself(at, posture_label(sign, k), list)
                               : diag::msg::CycleBetween(at, posture_label(sign, k), members.size(), list);
  for (Position p : members) {
    const Constraint& c = sign.constraint(g.ids[p]);
    std::string reads;
    for (const auto& [q, key] : g.read_what[p]) {
      if (!in_cycle.count(q)) continue;
      std::string determined_by = "`" + describe(sign.constraint(g.ids[q])) + "`";
      if (q == p) determined_by = diag::msg::Itself();
      reads += (reads.empty() ? "" : "; ") +
               (key.empty() ? diag::msg::ReadsTargetOf(determined_by) : diag::msg::ReadsDeterminedBy(key, determined_by));
    }
    d.note(diag::msg::ConstraintReads(describe(c), reads),

           c.range.valid() ? std::optional<SourceRange>(c.range) : std::nullopt);
    add_context_notes(d, c, "  ");
  }
  return d;
}

// Rewrites one key posture's targets in dependency order.
class Substitution {
 public:
  Substitution(Sign& sign, const PostureGraph& g) : sign_(sign), g_(g), live_(g.ids.size(), false) {}

  void run(Position p) {
    Constraint& c = sign_.constraints[g_.ids[p]];
    c.target = rewrite(c.target);
    c.depends_on.clear();
    for (Position q : g_.reads[p]) c.depends_on.push_back(g_.ids[q]);
    std::sort(c.depends_on.begin(), c.depends_on.end());
    bool live = false;
    for_each_node(sign_, c.target, [&](ExprId, const Expr& e) {
      if (read_key(e)) live = true;
      if (auto* t = std::get_if<TargetOf>(&e.node))
        if (auto it = g_.position.find(t->constraint); it == g_.position.end() || live_[it->second])
          live = true;
    });
    live_[p] = live;
    c.live = live;
  }

  // A constraint in or behind a cycle: no substitution, reads stay live.
  void leave(Position p) {
    Constraint& c = sign_.constraints[g_.ids[p]];
    c.depends_on.clear();
    for (Position q : g_.reads[p]) c.depends_on.push_back(g_.ids[q]);
    std::sort(c.depends_on.begin(), c.depends_on.end());
    bool live = false;
    for_each_node(sign_, c.target, [&](ExprId, const Expr& e) {
      if (read_key(e) || std::holds_alternative<TargetOf>(e.node)) live = true;
    });
    live_[p] = live;
    c.live = live;
  }

 private:
  // The node reading `key`, if a constraint determines it.
  std::optional<Expr> substitute(const Expr& e, const std::string& key) {
    auto it = g_.determiner.find(key);
    if (it == g_.determiner.end()) return std::nullopt;
    ConstraintId by = g_.ids[it->second];
    const Constraint& c2 = sign_.constraint(by);
    if (c2.kind == ConstraintKind::Place) return Expr{e.type, TargetOf{by}, e.range};
    if (auto v = fold_vector(sign_, c2.target))
      if (auto unit = normalised(*v)) return Expr{Type::Direction, ConstVector{*unit}, e.range};
    return Expr{Type::Direction, TargetOf{by}, e.range};
  }

  ExprId rewrite(ExprId id) {
    if (!sign_.exprs.contains(id)) return id;
    if (auto it = memo_.find(id); it != memo_.end()) return it->second;
    Expr e = sign_.expr(id);  // a copy: add_expr may reallocate
    ExprId result = id;
    if (auto key = read_key(e)) {
      if (auto sub = substitute(e, *key)) result = sign_.exprs.push_back(std::move(*sub));
    } else if (auto* v = std::get_if<VectorOf>(&e.node)) {
      VectorOf n{rewrite(v->x), rewrite(v->y), rewrite(v->z)};
      if (!(n.x == v->x && n.y == v->y && n.z == v->z)) result = sign_.exprs.push_back({e.type, n, e.range});
    } else if (auto* s = std::get_if<Scaled>(&e.node)) {
      Scaled n{rewrite(s->vector), rewrite(s->length)};
      if (!(n.vector == s->vector && n.length == s->length)) result = sign_.exprs.push_back({e.type, n, e.range});
    } else if (auto* a = std::get_if<Arith>(&e.node)) {
      Arith n{a->op, rewrite(a->lhs), a->op == Op::Neg ? a->rhs : rewrite(a->rhs)};
      if (!(n.lhs == a->lhs && n.rhs == a->rhs)) result = sign_.exprs.push_back({e.type, n, e.range});
    }
    memo_[id] = result;
    return result;
  }

  Sign& sign_;
  const PostureGraph& g_;
  PerPosition<bool> live_;
  std::unordered_map<ExprId, ExprId> memo_;
};

}  // namespace

std::vector<diag::Diagnostic> order_constraints(Sign& sign) {
  std::vector<diag::Diagnostic> out;
  for (std::size_t k = 0; k < sign.key_postures.size(); ++k) {
    PostureGraph g = build_graph(sign, sign.key_postures[k]);
    std::vector<Position> order = topological_order(g);
    PerPosition<bool> ordered(g.ids.size(), false);
    for (Position p : order) ordered[p] = true;
    for (const auto& cycle : find_cycles(g, ordered)) out.push_back(report_cycle(sign, k, g, cycle));

    Substitution substitution(sign, g);
    std::vector<ConstraintId> result;
    for (Position p : order) {
      substitution.run(p);
      result.push_back(g.ids[p]);
    }
    for (Position p : g.ids.ids()) {
      if (ordered[p]) continue;
      substitution.leave(p);
      result.push_back(g.ids[p]);
    }
    sign.key_postures[k].constraints = std::move(result);
  }
  return out;
}

}  // namespace zebc::ir
