#include "lawsim/request.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "output/csv.hpp"
#include "simulation/parameters.hpp"

namespace lawsim_cli {

namespace {

// The law's initial state for its (possibly overridden) parameters.
Eigen::VectorXd initial_ctrl(const gen::LawInfo& law, const Eigen::VectorXd& law_params) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(law.num_ctrl_states);
  if (law.ctrl_init) law.ctrl_init(law_params.data(), c.data());
  return c;
}


}  // namespace

std::vector<std::string> names_of(const char* const* names, int count) {
  return count > 0 ? std::vector<std::string>(names, names + count) : std::vector<std::string>();
}

std::string join(const std::vector<std::string>& items) {
  return items.empty() ? std::string("none") : fmt::format("{}", fmt::join(items, ", "));
}

namespace {

// A finite number, all of `text` (strtod's syntax, in the C locale).
double parse_number(std::string_view option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0') usage_error("{}: '{}' is not a number", option, text);
  if (!std::isfinite(value)) usage_error("{}: '{}' is not a finite number", option, text);
  return value;
}

double parse_positive(std::string_view option, const std::string& text) {
  const double value = parse_number(option, text);
  if (value <= 0.0) usage_error("{}: must be positive, got '{}'", option, text);
  return value;
}

long parse_count(std::string_view option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(begin, &end, 10);
  if (end == begin || *end != '\0' || errno == ERANGE || value < 1) {
    usage_error("{}: expected a whole number of at least 1, got '{}'", option, text);
  }
  return value;
}

// Comma-separated numbers, one per name; `what` says whose they are in the message.
Eigen::VectorXd parse_vector(std::string_view option, const std::string& text, const std::vector<std::string>& names,
                             std::string_view what) {
  std::vector<double> values;
  if (!text.empty()) {
    std::size_t begin = 0;
    for (;;) {
      const std::size_t comma = text.find(',', begin);
      values.push_back(parse_number(option, text.substr(begin, comma - begin)));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
  }
  if (values.size() != names.size()) {
    usage_error("{}: expected {} values for {} ({}), got {}", option, names.size(), what, join(names), values.size());
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// A copy of a generated array of defaults (nullptr when count is 0).
Eigen::VectorXd defaults(const double* values, int count) {
  return count > 0 ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(values, count)) : Eigen::VectorXd();
}

const gen::LawInfo* find_law(const std::string& name, const LawList& laws, const std::string& spec) {
  if (name.empty()) usage_error("--law: a law is required (see --list-laws)");
  for (const gen::LawInfo* law : laws) {
    if (name == law->name) return law;
  }
  if (spec.empty()) usage_error("--law: unknown law '{}' (see --list-laws)", name);
  std::vector<std::string> names;
  for (const gen::LawInfo* law : laws) names.push_back(law->name);
  usage_error("--law: '{}' is not a law of --spec '{}' (it has: {})", name, spec, join(names));
}

// Applies one --set; the key is NAME, plant.NAME or law.NAME.
void apply_set(const std::string& assignment, const gen::LawInfo& law, Eigen::VectorXd& plant_params,
               Eigen::VectorXd& law_params) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) usage_error("--set: expected NAME=VALUE, got '{}'", assignment);
  std::string name = assignment.substr(0, eq);
  const double value = parse_number(fmt::format("--set {}", name), assignment.substr(eq + 1));

  bool to_plant = true;
  bool to_law = true;
  if (name.rfind("plant.", 0) == 0) {
    name.erase(0, 6);
    to_law = false;
  } else if (name.rfind("law.", 0) == 0) {
    name.erase(0, 4);
    to_plant = false;
  }
  const auto plant_names = names_of(law.plant->param_names, law.plant->num_params);
  const auto law_names = names_of(law.param_names, law.num_params);
  const auto assign = [&](const std::vector<std::string>& names, Eigen::VectorXd& params) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return false;
    params[it - names.begin()] = value;
    return true;
  };
  const bool in_plant = to_plant && assign(plant_names, plant_params);
  const bool in_law = to_law && assign(law_names, law_params);
  if (in_plant || in_law) return;
  if (!to_law) usage_error("--set: plant '{}' has no parameter '{}' (it has: {})", law.plant->name, name, join(plant_names));
  if (!to_plant) usage_error("--set: law '{}' has no parameter '{}' (it has: {})", law.name, name, join(law_names));
  usage_error("--set: no parameter '{}' in plant '{}' or law '{}' (they have: {})", name, law.plant->name, law.name,
              join(law_names));
}

void parse_method(const std::string& text, lawsim::SimOptions& sim) {
  constexpr std::string_view kSampled = "sampled:";
  if (text == "rk4") {
    sim.method = lawsim::Method::kRk4;
  } else if (text == "dopri5") {
    sim.method = lawsim::Method::kDopri5;
  } else if (text.rfind(kSampled, 0) == 0) {
    sim.method = lawsim::Method::kSampled;
    const std::string rate = text.substr(kSampled.size());
    if (rate.empty()) usage_error("--method: sampled:HZ needs a sampling rate, got '{}'", text);
    sim.sample_rate = parse_number("--method", rate);
    if (sim.sample_rate <= 0.0) usage_error("--method: the sampling rate must be positive, got '{}'", text);
  } else {
    usage_error("--method: expected rk4, dopri5 or sampled:HZ, got '{}'", text);
  }
}

}  // namespace

std::string method_name(const lawsim::SimOptions& sim) {
  switch (sim.method) {
    case lawsim::Method::kRk4: return "rk4";
    case lawsim::Method::kDopri5: return "dopri5";
    case lawsim::Method::kSampled: return fmt::format("sampled:{}", sim.sample_rate);
  }
  return "unknown";
}

Request check(const CommandLine& cl, const LawList& laws) {
  Request r;
  r.law = find_law(cl.law, laws, cl.spec);
  const gen::LawInfo& law = *r.law;
  const gen::PlantInfo& plant = *law.plant;

  r.plant_params = defaults(plant.param_defaults, plant.num_params);
  r.law_params = defaults(law.param_defaults, law.num_params);
  for (const auto& assignment : cl.sets) apply_set(assignment, law, r.plant_params, r.law_params);
  if (auto violation = lawsim::check_constraints(law, r.plant_params, r.law_params)) usage_error("--set: {}", *violation);

  const auto state_names = names_of(plant.state_names, plant.num_states);
  const auto ctrl_names = names_of(law.ctrl_state_names, law.num_ctrl_states);
  r.x0 = cl.ic_given ? parse_vector("--ic", cl.ic, state_names, fmt::format("the states of plant '{}'", plant.name))
                     : Eigen::VectorXd::Zero(plant.num_states);
  r.c0 = cl.ctrl_ic_given ? parse_vector("--ctrl-ic", cl.ctrl_ic, ctrl_names,
                                         fmt::format("the controller states of law '{}'", law.name))
                          : initial_ctrl(law, r.law_params);

  r.sim.t_end = parse_positive("--t-end", cl.t_end);
  parse_method(cl.method, r.sim);
  r.sim.step = parse_positive("--h", cl.h);
  r.sim.rtol = parse_positive("--rtol", cl.rtol);
  r.sim.atol = parse_positive("--atol", cl.atol);
  r.sim.output_dt = parse_positive("--output-dt", cl.output_dt);
  r.sim.max_steps = parse_count("--max-steps", cl.max_steps);
  r.sim.divergence_bound = parse_positive("--divergence-bound", cl.divergence_bound);
  r.sim.angle_states.assign(plant.angle_states, plant.angle_states + plant.num_angle_states);
  if (cl.repeat_given) {
    const long repeat = parse_count("--repeat", cl.repeat);
    if (repeat > 1'000'000) usage_error("--repeat: at most 1000000 runs, got '{}'", cl.repeat);
    r.repeat = static_cast<int>(repeat);
  }
  if (cl.csv_given) {
    if (lawsim::exceeds_row_cap(r.sim.t_end - r.sim.t0, r.sim.output_dt)) {
      usage_error("--output-dt: --t-end {} / --output-dt {} gives more than {} CSV rows", r.sim.t_end,
                  r.sim.output_dt, lawsim::kMaxTrajectoryRows);
    }
    r.csv = cl.csv;
  }
  r.json = cl.json;
  return r;
}

}  // namespace lawsim_cli
