#include "dependency_cycles.hpp"

#include <algorithm>
#include <set>
#include <string>

namespace sfc::manifest::detail {

namespace {

struct Edge {
  std::size_t producer;
  const InputSpec* input;  // on the consumer
};

class CycleFinder {
 public:
  explicit CycleFinder(const std::vector<ModuleSpec>& modules) : modules_(modules), inbound_(modules.size()) {
    for (std::size_t consumer = 0; consumer < modules.size(); ++consumer)
      for (const auto& input : modules[consumer].inputs)
        for (std::size_t producer = 0; producer < modules.size(); ++producer)
          if (producer != consumer && modules[producer].name == input.from.module) {
            inbound_[consumer].push_back({producer, &input});
            break;
          }
  }

  std::vector<Diagnostic> run() {
    state_.assign(modules_.size(), State::unvisited);
    for (std::size_t m = 0; m < modules_.size(); ++m)
      if (state_[m] == State::unvisited) visit(m);
    return std::move(found_);
  }

 private:
  enum class State { unvisited, on_path, done };

  // Walks against the data flow (consumer to producer), so the path is reversed data flow.
  void visit(std::size_t m) {
    state_[m] = State::on_path;
    path_.push_back(m);
    for (const Edge& edge : inbound_[m]) {
      if (state_[edge.producer] == State::on_path) {
        report(edge);
      } else if (state_[edge.producer] == State::unvisited) {
        visit(edge.producer);
      }
    }
    path_.pop_back();
    state_[m] = State::done;
  }

  void report(const Edge& closing) {
    const auto start = std::find(path_.begin(), path_.end(), closing.producer);
    // The path from the closing producer P to the consumer C that reads it; each entry reads from the
    // next, so data flows from the back to the front, and from P into C.
    std::vector<std::size_t> cycle(start, path_.end());
    std::set<std::size_t> members(cycle.begin(), cycle.end());
    if (!reported_.insert(members).second) return;
    std::reverse(cycle.begin(), cycle.end());                  // C ... P: data-flow order, ending at P
    std::rotate(cycle.begin(), cycle.end() - 1, cycle.end());  // P C ...: start where the loop closes
    std::string names;
    for (std::size_t m : cycle) names += modules_[m].name + " -> ";
    names += modules_[cycle.front()].name;
    found_.push_back({closing.input->from.where,
                      "dependency cycle: " + names + " (each module reads from the one before it); " +
                          "modules must form a pipeline without loops"});
  }

  const std::vector<ModuleSpec>& modules_;
  std::vector<std::vector<Edge>> inbound_;
  std::vector<State> state_;
  std::vector<std::size_t> path_;
  std::set<std::set<std::size_t>> reported_;
  std::vector<Diagnostic> found_;
};

}  // namespace

std::vector<Diagnostic> find_dependency_cycles(const std::vector<ModuleSpec>& modules) {
  return CycleFinder(modules).run();
}

}  // namespace sfc::manifest::detail
