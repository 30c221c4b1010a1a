#include "emit/function_emitter.hpp"

#include "emit/cse.hpp"
#include "emit/cxx_printer.hpp"
#include "emit/expr_printer.hpp"
#include "emit/expr_graph.hpp"

namespace lawgen::emit {

EmittedFunction emit_function(const FunctionDef& def, const Dialect& dialect) {
  std::vector<GiNaC::ex> symbols;
  std::vector<std::string> names;
  std::vector<std::pair<size_t, size_t>> slot;  // symbol -> (input array, index)
  for (size_t a = 0; a < def.inputs.size(); ++a)
    for (size_t i = 0; i < def.inputs[a].symbols.size(); ++i) {
      symbols.push_back(def.inputs[a].symbols[i]);
      names.push_back(GiNaC::ex_to<GiNaC::symbol>(def.inputs[a].symbols[i]).get_name());
      slot.emplace_back(a, i);
    }

  ExprGraph graph(symbols, names, def.constants);
  std::vector<int> roots;
  for (const auto& out : def.outputs)
    for (const auto& v : out.values) {
      try {
        roots.push_back(graph.add(v));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(def.name + ": output " + out.name + "[" + std::to_string(roots.size()) +
                                    "]: " + e.what());
      }
    }

  const Schedule schedule = schedule_temporaries(graph, roots);
  const PrintedBody printed = print_body(graph, schedule, roots, dialect);

  EmittedFunction f;
  f.name = def.name;
  f.ops = printed.ops;
  f.temporaries = schedule.temporaries.size();

  std::vector<bool> array_used(def.inputs.size(), false);
  for (size_t k = 0; k < symbols.size(); ++k)
    if (printed.symbol_used[k]) array_used[slot[k].first] = true;

  for (const auto& fn : printed.std_functions)
    if (std::string line = dialect.using_declaration(fn); !line.empty()) f.body.push_back(std::move(line));
  const std::string scalar = dialect.scalar();
  // An input array or output the body does not touch: unnamed in C++, named and cast to void in C99.
  auto unused = [&](const std::string& name) {
    if (dialect.unnamed_parameters()) return "/*" + name + "*/";
    f.body.push_back("(void)" + name + ";");
    return name;
  };
  std::string params;
  for (size_t a = 0; a < def.inputs.size(); ++a) {
    const std::string& n = def.inputs[a].name;
    params += std::string(params.empty() ? "" : ", ") + "const " + scalar + "* " + (array_used[a] ? n : unused(n));
  }
  for (const auto& out : def.outputs) {
    const std::string& n = out.name;
    params += (params.empty() ? "" : ", ") + scalar + "* " + (out.values.empty() ? unused(n) : n);
  }
  f.parameters = params;
  for (size_t k = 0; k < symbols.size(); ++k)
    if (printed.symbol_used[k])
      f.body.push_back("const " + scalar + " " + names[k] + " = " + def.inputs[slot[k].first].name + "[" +
                       std::to_string(slot[k].second) + "];");
  for (const auto& t : printed.temporaries) f.body.push_back(t);
  size_t r = 0;
  for (const auto& out : def.outputs)
    for (size_t i = 0; i < out.values.size(); ++i)
      f.body.push_back(out.name + "[" + std::to_string(i) + "] = " + printed.outputs[r++] + ";");
  return f;
}

EmittedFunction emit_function(const FunctionDef& def) { return emit_function(def, CxxDialect()); }

}  // namespace lawgen::emit
