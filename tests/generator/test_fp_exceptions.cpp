// Floating-point exceptions of the generated code: every plant rhs, law eval, monitors and
// ctrl_init (double and float) and every design map of the registry, evaluated with FE_INVALID,
// FE_DIVBYZERO and FE_OVERFLOW trapping (feenableexcept), on random and singular inputs of the
// documented domain. Each plant, law or map runs in a forked child, so a trap (SIGFPE) or a
// non-finite output becomes a failure naming the function, the exception and the input.
//
// The singularity policy under test (generator/laws/steps_transforms.cpp, the recipes' notes):
//   - the only state-dependent denominator is the determinant of a decoupling matrix that a
//     `linearize` step inverts, the thrust ubar of the flat designs; every denominator in ubar is
//     shifted to ubar + delta*sign_nz(ubar) with delta > 0, and sign_nz is never 0, so
//     |denominator| >= delta for every real ubar, zero thrust included;
//   - every other denominator is a parameter the spec declares positive or nonzero (m, J, eps,
//     phi, g, ...); a parameter declared neither may be anything, 0 included;
//   - square roots are of |.| (super-twisting); no law divides by cos(theta): theta is free.
// So every finite state, controller state and input is in the domain, with the parameters of
// their declared signs: no input here may raise one of the three exceptions.
#include <fenv.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "generated_float.hpp"
#include "registry.hpp"
#include "spec/project.hpp"

namespace lawgen {
namespace {

constexpr int kTrapped = 3, kNotFinite = 4;
constexpr double kPi = 3.14159265358979323846;

// One evaluation of a generated function; false when an output is not finite.
struct Call {
  std::string what;
  std::function<bool()> run;
};

int g_report_fd = -1;

void on_sigfpe(int, siginfo_t* info, void*) {
  const int code = info->si_code;
  (void)!write(g_report_fd, &code, sizeof code);
  _exit(kTrapped);
}

const char* exception_name(int si_code) {
  switch (si_code) {
    case FPE_FLTINV: return "FE_INVALID";
    case FPE_FLTDIV: return "FE_DIVBYZERO";
    case FPE_FLTOVF: return "FE_OVERFLOW";
    default: return "SIGFPE";
  }
}

// Runs the calls in a child with the exceptions trapping; the child reports the index of each
// call before making it, so the last index read is the call that trapped.
void run_trapping(const std::string& subject, const std::vector<Call>& calls) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(fds[0]);
    g_report_fd = fds[1];
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_sigfpe;
    sa.sa_flags = SA_SIGINFO;
    sigaction(SIGFPE, &sa, nullptr);
    feclearexcept(FE_ALL_EXCEPT);
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    for (int i = 0; i < static_cast<int>(calls.size()); ++i) {
      (void)!write(fds[1], &i, sizeof i);
      if (!calls[static_cast<size_t>(i)].run()) _exit(kNotFinite);
    }
    _exit(0);
  }
  close(fds[1]);
  std::vector<int> report;
  int v = 0;
  while (read(fds[0], &v, sizeof v) == static_cast<ssize_t>(sizeof v)) report.push_back(v);
  close(fds[0]);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << subject << ": the child died of signal " << WTERMSIG(status);
  const int code = WEXITSTATUS(status);
  if (code == 0) {
    EXPECT_EQ(report.size(), calls.size()) << subject;
    std::printf("[ fp       ] %-28s %zu evaluations, no exception\n", subject.c_str(), calls.size());
    return;
  }
  const size_t last = report.size() - (code == kTrapped ? 2 : 1);
  ASSERT_LT(last, report.size()) << subject << ": exit " << code << " before any call";
  const Call& c = calls[static_cast<size_t>(report[last])];
  if (code == kTrapped)
    ADD_FAILURE() << exception_name(report.back()) << " in " << c.what;
  else if (code == kNotFinite)
    ADD_FAILURE() << "non-finite output of " << c.what;
  else
    ADD_FAILURE() << subject << ": child exit " << code;
}

std::unique_ptr<Project> project() { return load_project(LAWGEN_NUMERIC_SPEC, Overrides{}); }

// Parameters in their declared domain: positive in [0.5, 2], nonzero +-[0.05, 1.5], any other
// +-[0, 1.5] or exactly 0 (zero_free).
class Domain {
 public:
  explicit Domain(unsigned seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double param(const Parameter& p, bool zero_free) {
    if (p.positive) return uniform(0.5, 2.0);
    if (!p.nonzero && zero_free) return 0.0;
    const double v = uniform(p.nonzero ? 0.05 : 0.0, 1.5);
    return uniform(0, 1) < 0.5 ? -v : v;
  }
  std::vector<double> params(const std::vector<const Parameter*>& ps, bool zero_free) {
    std::vector<double> v;
    for (const Parameter* p : ps) v.push_back(param(*p, zero_free));
    return v;
  }
  std::vector<double> point(size_t n, double range) {
    std::vector<double> v(n);
    for (double& x : v) x = uniform(-range, range);
    return v;
  }

 private:
  std::mt19937_64 rng_;
};

std::string named(const char* const* names, const std::vector<double>& v) {
  std::ostringstream os;
  os.precision(17);
  for (size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << (names ? names[i] : "?") << " = " << v[i];
  return os.str();
}

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
bool finite(const std::vector<float>& v) {
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

std::vector<float> to_float(const std::vector<double>& v) { return {v.begin(), v.end()}; }

// The singular values every coordinate is set to in turn, the others random: zero of both signs
// (zero thrust, theta = 0) and the quarter and half turns of an angle.
const double kSingular[] = {0.0, -0.0, kPi / 2, -kPi / 2, kPi};

std::string value_label(double v) {
  if (v == 0) return std::signbit(v) ? "-0" : "+0";
  return std::to_string(v);
}

// A state-like input: the vectors of one evaluation and what to call it.
struct Input {
  std::string label;
  std::vector<std::vector<double>> parts;  // e.g. state, ctrl
  std::vector<double> params;
};

// Random and singular inputs for functions reading `sizes` vectors (state, ctrl or state, input).
std::vector<Input> inputs(Domain& d, const std::vector<size_t>& sizes, const std::vector<const Parameter*>& ps,
                          const std::vector<const char* const*>& names) {
  std::vector<Input> out;
  auto random_parts = [&](double range) {
    std::vector<std::vector<double>> parts;
    for (size_t n : sizes) parts.push_back(d.point(n, range));
    return parts;
  };
  std::vector<std::vector<double>> zero;
  for (size_t n : sizes) zero.emplace_back(n, 0.0);
  std::vector<double> defaults;
  for (const Parameter* p : ps) defaults.push_back(p->value);
  out.push_back({"all zero, default parameters", zero, defaults});
  out.push_back({"all zero, undeclared-sign parameters 0", zero, d.params(ps, true)});
  for (size_t part = 0; part < sizes.size(); ++part)
    for (size_t i = 0; i < sizes[part]; ++i)
      for (double v : kSingular)
        for (int k = 0; k < 3; ++k) {
          Input in{"", random_parts(1.5), k == 0 ? defaults : d.params(ps, false)};
          in.parts[part][i] = v;
          in.label = std::string(names[part] ? names[part][i] : "?") + " = " + value_label(v);
          out.push_back(in);
        }
  for (int k = 0; k < 300; ++k) out.push_back({"random in [-1.5, 1.5]", random_parts(1.5), d.params(ps, false)});
  for (int k = 0; k < 100; ++k) out.push_back({"random in [-100, 100]", random_parts(100), d.params(ps, false)});
  for (int k = 0; k < 50; ++k) out.push_back({"random, undeclared-sign parameters 0", random_parts(1.5), d.params(ps, true)});
  return out;
}

std::string describe(const std::string& fn, const Input& in, const std::vector<const char* const*>& names,
                     const char* const* param_names) {
  std::string s = fn + " at " + in.label + ": ";
  for (size_t p = 0; p < in.parts.size(); ++p) s += "[" + named(names[p], in.parts[p]) + "] ";
  return s + "params [" + named(param_names, in.params) + "]";
}

const Law& find_law(const Project& proj, const std::string& name) {
  for (const auto& l : proj.laws)
    if (l.qualified_name() == name) return l;
  throw std::runtime_error("no law " + name + " in the project");
}

TEST(GeneratedFpExceptions, Laws) {
  auto proj = project();
  Domain d(11);
  for (size_t k = 0; k < lawgen_generated::kLaws.size(); ++k) {
    const auto& info = *lawgen_generated::kLaws[k];
    const LawF32& f32 = kLawsF32[k];
    const Law& law = find_law(*proj, info.name);
    std::vector<const Parameter*> ps;
    for (const auto& p : law.plant->params) ps.push_back(&p);
    for (const auto& p : law.params) ps.push_back(&p);
    ASSERT_EQ(ps.size(), static_cast<size_t>(info.num_params)) << info.name;
    const std::vector<const char* const*> names{info.plant->state_names, info.ctrl_state_names};
    const size_t nx = static_cast<size_t>(info.plant->num_states), nc = static_cast<size_t>(info.num_ctrl_states);
    const size_t nu = static_cast<size_t>(info.plant->num_inputs), nm = static_cast<size_t>(info.num_monitors);
    std::vector<Call> calls;
    for (const Input& in : inputs(d, {nx, nc}, ps, names)) {
      const auto what = [&](const char* fn) { return describe(std::string(info.name) + " " + fn, in, names, info.param_names); };
      const std::vector<double> x = in.parts[0], c = in.parts[1], prm = in.params;
      calls.push_back({what("eval<double>"), [=, &info] {
                         std::vector<double> u(nu), cd(nc + 1);
                         info.eval(x.data(), c.data(), prm.data(), u.data(), cd.data());
                         return finite(u) && finite(cd);
                       }});
      calls.push_back({what("eval<float>"), [=] {
                         const auto xf = to_float(x), cf = to_float(c), pf = to_float(prm);
                         std::vector<float> u(nu), cd(nc + 1);
                         f32.eval(xf.data(), cf.data(), pf.data(), u.data(), cd.data());
                         return finite(u) && finite(cd);
                       }});
      calls.push_back({what("monitors<double>"), [=, &info] {
                         std::vector<double> m(nm + 1);
                         info.monitors(x.data(), c.data(), prm.data(), m.data());
                         return finite(m);
                       }});
      calls.push_back({what("monitors<float>"), [=] {
                         const auto xf = to_float(x), cf = to_float(c), pf = to_float(prm);
                         std::vector<float> m(nm + 1);
                         f32.monitors(xf.data(), cf.data(), pf.data(), m.data());
                         return finite(m);
                       }});
      calls.push_back({what("ctrl_init<double>, then eval<double> from it"), [=, &info] {
                         std::vector<double> c0(nc + 1), u(nu), cd(nc + 1);
                         info.ctrl_init(prm.data(), c0.data());
                         info.eval(x.data(), c0.data(), prm.data(), u.data(), cd.data());
                         return finite(c0) && finite(u) && finite(cd);
                       }});
      calls.push_back({what("ctrl_init<float>, then eval<float> from it"), [=] {
                         const auto xf = to_float(x), pf = to_float(prm);
                         std::vector<float> c0(nc + 1), u(nu), cd(nc + 1);
                         f32.ctrl_init(pf.data(), c0.data());
                         f32.eval(xf.data(), c0.data(), pf.data(), u.data(), cd.data());
                         return finite(c0) && finite(u) && finite(cd);
                       }});
    }
    run_trapping(info.name, calls);
  }
}

TEST(GeneratedFpExceptions, Plants) {
  auto proj = project();
  Domain d(12);
  for (size_t k = 0; k < lawgen_generated::kPlants.size(); ++k) {
    const auto& info = *lawgen_generated::kPlants[k];
    const PlantF32& f32 = kPlantsF32[k];
    const Plant* plant = proj->find_plant(info.name);
    ASSERT_NE(plant, nullptr) << info.name;
    std::vector<const Parameter*> ps;
    for (const auto& p : plant->params) ps.push_back(&p);
    const std::vector<const char* const*> names{info.state_names, info.input_names};
    const size_t nx = static_cast<size_t>(info.num_states);
    std::vector<Call> calls;
    for (const Input& in : inputs(d, {nx, static_cast<size_t>(info.num_inputs)}, ps, names)) {
      const std::vector<double> x = in.parts[0], u = in.parts[1], prm = in.params;
      calls.push_back({describe(std::string(info.name) + " rhs<double>", in, names, info.param_names), [=, &info] {
                         std::vector<double> xd(nx);
                         info.rhs(x.data(), u.data(), prm.data(), xd.data());
                         return finite(xd);
                       }});
      calls.push_back({describe(std::string(info.name) + " rhs<float>", in, names, info.param_names), [=] {
                         const auto xf = to_float(x), uf = to_float(u), pf = to_float(prm);
                         std::vector<float> xd(nx);
                         f32.rhs(xf.data(), uf.data(), pf.data(), xd.data());
                         return finite(xd);
                       }});
    }
    run_trapping(info.name, calls);
  }
}

TEST(GeneratedFpExceptions, DesignMaps) {
  auto proj = project();
  Domain d(13);
  for (size_t k = 0; k < lawgen_generated::kDesignMaps.size(); ++k) {
    const auto& info = *lawgen_generated::kDesignMaps[k];
    const Law& law = find_law(*proj, info.law->name);
    ASSERT_NE(law.true_plant, nullptr) << info.law->name;
    std::vector<const Parameter*> ps;
    for (const auto& p : law.true_plant->params) ps.push_back(&p);
    const std::vector<const char* const*> names{info.true_plant->state_names};
    const size_t nx = static_cast<size_t>(info.true_plant->num_states);
    const size_t nz = static_cast<size_t>(info.law->plant->num_states);
    std::vector<Call> calls;
    for (const Input& in : inputs(d, {nx}, ps, names)) {
      const std::vector<double> x = in.parts[0], prm = in.params;
      calls.push_back({describe(std::string(info.law->name) + " design_state_from_plant, then back", in, names,
                                info.true_plant->param_names),
                       [=, &info] {
                         std::vector<double> z(nz), back(nx);
                         info.design_from_plant(x.data(), prm.data(), z.data());
                         info.plant_from_design(z.data(), prm.data(), back.data());
                         return finite(z) && finite(back);
                       }});
    }
    run_trapping(std::string(info.law->name) + " maps", calls);
  }
}

}  // namespace
}  // namespace lawgen
