#include "lawrun/shards/shard.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lawrun/report/report.hpp"

namespace lawrun {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "lawrun-shard";
constexpr int kFormatVersion = 1;

// A double exactly: JSON has no non-finite numbers, so those are strings.
json number(double value) {
  if (std::isfinite(value)) return value;
  return std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf";
}

double number_of(const json& value) {
  if (!value.is_string()) return value.get<double>();
  const auto& text = value.get_ref<const std::string&>();
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::invalid_argument(fmt::format("\"{}\" is not a number", text));
}

json optional_number(const std::optional<double>& value) { return value ? number(*value) : json(nullptr); }

std::optional<double> optional_number_of(const json& value) {
  return value.is_null() ? std::nullopt : std::optional<double>(number_of(value));
}

json vector(const Eigen::VectorXd& values) {
  json items = json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i) items.push_back(number(values[i]));
  return items;
}

Eigen::VectorXd vector_of(const json& items) {
  Eigen::VectorXd values(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) values[static_cast<Eigen::Index>(i)] = number_of(items.at(i));
  return values;
}

json summary_json(const lawsim::Summary& s) {
  json attitudes = json::array();
  for (const auto& a : s.attitudes) {
    attitudes.push_back({{"state", a.state},
                         {"max_abs", number(a.max_abs)},
                         {"final_value", number(a.final_value)},
                         {"tail_min", number(a.tail_min)},
                         {"tail_max", number(a.tail_max)},
                         {"tail_max_abs_wrapped", number(a.tail_max_abs_wrapped)}});
  }
  return {{"termination", lawsim::to_string(s.termination)},
          {"final_time", number(s.final_time)},
          {"final_state", vector(s.final_state)},
          {"final_state_norm", number(s.final_state_norm)},
          {"settled", s.settled},
          {"settling_time", optional_number(s.settling_time)},
          {"divergence_time", optional_number(s.divergence_time)},
          {"peak_abs_input", vector(s.peak_abs_input)},
          {"saturated_fraction", vector(s.saturated_fraction)},
          {"max_abs_state", vector(s.max_abs_state)},
          {"accepted_steps", s.accepted_steps},
          {"rejected_steps", s.rejected_steps},
          {"rhs_evals", s.rhs_evals},
          {"law_evals", s.law_evals},
          {"settled_modulo_turns", s.settled_modulo_turns},
          {"settling_time_modulo_turns", optional_number(s.settling_time_modulo_turns)},
          {"attitudes", attitudes},
          {"stall_mean_step", optional_number(s.stall_mean_step)},
          {"stall_min_mean_step", number(s.stall_min_mean_step)}};
}

lawsim::Termination termination_of(const std::string& name) {
  using lawsim::Termination;
  for (const auto t : {Termination::kCompleted, Termination::kDiverged, Termination::kStepSizeTooSmall,
                       Termination::kStepLimit, Termination::kStalled}) {
    if (name == lawsim::to_string(t)) return t;
  }
  throw std::invalid_argument(fmt::format("unknown termination \"{}\"", name));
}

lawsim::Summary summary_of(const json& j) {
  lawsim::Summary s;
  s.termination = termination_of(j.at("termination").get<std::string>());
  s.final_time = number_of(j.at("final_time"));
  s.final_state = vector_of(j.at("final_state"));
  s.final_state_norm = number_of(j.at("final_state_norm"));
  s.settled = j.at("settled").get<bool>();
  s.settling_time = optional_number_of(j.at("settling_time"));
  s.divergence_time = optional_number_of(j.at("divergence_time"));
  s.peak_abs_input = vector_of(j.at("peak_abs_input"));
  s.saturated_fraction = vector_of(j.at("saturated_fraction"));
  s.max_abs_state = vector_of(j.at("max_abs_state"));
  s.accepted_steps = j.at("accepted_steps").get<long>();
  s.rejected_steps = j.at("rejected_steps").get<long>();
  s.rhs_evals = j.at("rhs_evals").get<long>();
  s.law_evals = j.at("law_evals").get<long>();
  s.settled_modulo_turns = j.at("settled_modulo_turns").get<bool>();
  s.settling_time_modulo_turns = optional_number_of(j.at("settling_time_modulo_turns"));
  for (const auto& a : j.at("attitudes")) {
    s.attitudes.push_back({a.at("state").get<Eigen::Index>(), number_of(a.at("max_abs")),
                           number_of(a.at("final_value")), number_of(a.at("tail_min")), number_of(a.at("tail_max")),
                           number_of(a.at("tail_max_abs_wrapped"))});
  }
  s.stall_mean_step = optional_number_of(j.at("stall_mean_step"));
  s.stall_min_mean_step = number_of(j.at("stall_min_mean_step"));
  return s;
}

json outcome_json(const RunOutcome& o) {
  json extents = json::array();
  for (const auto& e : o.extents) extents.push_back({number(e.min), number(e.max)});
  return {{"summary", summary_json(o.summary)},
          {"variation_rate", vector(o.variation_rate)},
          {"max_abs_roll", number(o.max_abs_roll)},
          {"roll_left_band", o.roll_left_band},
          {"roll_exit_time", optional_number(o.roll_exit_time)},
          {"last_step", optional_number(o.last_step)},
          {"extents", extents}};
}

RunOutcome outcome_of(const json& j) {
  RunOutcome o;
  o.summary = summary_of(j.at("summary"));
  // The verdict is a function of the summary (simulation/run_class.hpp), as in execute().
  o.verdict = lawsim::classify(o.summary);
  o.variation_rate = vector_of(j.at("variation_rate"));
  o.max_abs_roll = number_of(j.at("max_abs_roll"));
  o.roll_left_band = j.at("roll_left_band").get<bool>();
  o.roll_exit_time = optional_number_of(j.at("roll_exit_time"));
  o.last_step = optional_number_of(j.at("last_step"));
  for (const auto& e : j.at("extents")) o.extents.push_back({number_of(e.at(0)), number_of(e.at(1))});
  return o;
}

lawsim::RunClass run_class_of(const std::string& name) {
  for (const auto c : lawsim::kRunClasses) {
    if (name == lawsim::to_string(c)) return c;
  }
  throw std::invalid_argument(fmt::format("unknown verdict \"{}\"", name));
}

json optional_string(const std::optional<std::string>& text) { return text ? json(*text) : json(nullptr); }

std::optional<std::string> optional_string_of(const json& value) {
  return value.is_null() ? std::nullopt : std::optional<std::string>(value.get<std::string>());
}

std::string shard_path(const std::string& folder) { return (fs::path(folder) / kShardFile).string(); }

// What in `o` does not have the shape `law`'s runs give it, or nullptr: the writers index these
// vectors by the plant's states and inputs and the CSV columns, so a shard file edited by hand
// must not reach them otherwise.
const char* misshapen(const RunOutcome& o, const gen::LawInfo& law) {
  const auto states = static_cast<Eigen::Index>(law.plant->num_states);
  const auto inputs = static_cast<Eigen::Index>(law.plant->num_inputs);
  if (o.summary.final_state.size() != states || o.summary.max_abs_state.size() != states) return "the states";
  if (o.summary.peak_abs_input.size() != inputs || o.summary.saturated_fraction.size() != inputs ||
      o.variation_rate.size() != inputs)
    return "the inputs";
  if (o.extents.size() != csv_columns(law).size()) return "the CSV columns";
  if (o.summary.attitudes.size() != static_cast<std::size_t>(law.plant->num_angle_states)) return "the angle states";
  for (std::size_t i = 0; i < o.summary.attitudes.size(); ++i) {
    if (o.summary.attitudes[i].state != law.plant->angle_states[i]) return "the angle states";
  }
  return nullptr;
}

}  // namespace

std::string ShardSpec::text() const { return fmt::format("{}/{}", index, count); }

ShardSpec parse_shard_spec(const std::string& text) {
  const auto slash = text.find('/');
  const auto whole = [](const std::string& digits) {
    if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::atoi(digits.c_str());
  };
  const int index = slash == std::string::npos ? -1 : whole(text.substr(0, slash));
  const int count = slash == std::string::npos ? -1 : whole(text.substr(slash + 1));
  if (index < 1 || count < 1 || index > count || count > kMaxShards) {
    throw InputError(fmt::format("--shard: expected K/N with 1 <= K <= N <= {}, got \"{}\"", kMaxShards, text));
  }
  return {index, count};
}

std::size_t region_start_count(const std::vector<RegionJob>& jobs) {
  std::size_t count = 0;
  for (const auto& job : jobs) count += job.starts.size();
  return count;
}

void write_shard_file(const ShardData& shard, const std::string& out_dir) {
  json runs = json::array();
  for (const auto& run : shard.runs) runs.push_back({{"index", run.index}, {"stem", run.stem}, {"outcome", outcome_json(run.outcome)}});
  json cells = json::array();
  for (const auto& c : shard.cells) {
    cells.push_back({{"index", c.index},
                     {"verdict", lawsim::to_string(c.cell.verdict)},
                     {"settling_time", optional_number(c.cell.settling_time)},
                     {"max_abs_roll", number(c.cell.max_abs_roll)},
                     {"roll_left_band", c.cell.roll_left_band}});
  }
  const ShardSource& s = shard.source;
  const json file = {{"format", kFormat},
                     {"format_version", kFormatVersion},
                     {"lawrun_version", s.lawrun_version},
                     {"laws", s.laws},
                     {"scenario_file", s.scenario_path},
                     {"scenario_text", s.scenario_text},
                     {"derivation_report", optional_string(s.derivation_path)},
                     {"derivation_text", optional_string(s.derivation_text)},
                     {"shard", shard.spec.index},
                     {"shards", shard.spec.count},
                     {"total_runs", shard.total_runs},
                     {"total_region_starts", shard.total_region_starts},
                     {"runs", runs},
                     {"region_starts", cells}};
  write_text_file(shard_path(out_dir), file.dump(1) + "\n");
}

ShardData read_shard_file(const std::string& folder) {
  const std::string path = shard_path(folder);
  const std::string text = read_input_file(path, "the shard file (is it a `lawrun --shard` output?)", kMaxShardFileBytes);
  ShardData shard;
  shard.folder = folder;
  try {
    const json file = json::parse(text);
    if (!file.is_object() || file.value("format", std::string()) != kFormat) {
      throw InputError(fmt::format("{}: not a lawrun shard file (\"format\" is not \"{}\")", path, kFormat));
    }
    if (file.at("format_version") != kFormatVersion) {
      throw InputError(fmt::format("{}: shard file format version {}, this lawrun reads {}", path,
                                   file.at("format_version").dump(), kFormatVersion));
    }
    ShardSource& s = shard.source;
    s.lawrun_version = file.at("lawrun_version").get<std::string>();
    s.laws = file.at("laws").get<std::vector<std::string>>();
    s.scenario_path = file.at("scenario_file").get<std::string>();
    s.scenario_text = file.at("scenario_text").get<std::string>();
    s.derivation_path = optional_string_of(file.at("derivation_report"));
    s.derivation_text = optional_string_of(file.at("derivation_text"));
    shard.spec = {file.at("shard").get<int>(), file.at("shards").get<int>()};
    if (shard.spec.count < 1 || shard.spec.index < 1 || shard.spec.index > shard.spec.count) {
      throw InputError(fmt::format("{}: shard {} is not a shard K/N with 1 <= K <= N", path, shard.spec.text()));
    }
    shard.total_runs = file.at("total_runs").get<std::size_t>();
    shard.total_region_starts = file.at("total_region_starts").get<std::size_t>();
    for (const auto& run : file.at("runs")) {
      shard.runs.push_back({run.at("index").get<std::size_t>(), run.at("stem").get<std::string>(), outcome_of(run.at("outcome"))});
    }
    for (const auto& c : file.at("region_starts")) {
      shard.cells.push_back({c.at("index").get<std::size_t>(),
                             {run_class_of(c.at("verdict").get<std::string>()), optional_number_of(c.at("settling_time")),
                              number_of(c.at("max_abs_roll")), c.at("roll_left_band").get<bool>()}});
    }
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: not a valid lawrun shard file: {}", path, e.what()));
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: not a valid lawrun shard file: {}", path, e.what()));
  }
  return shard;
}

void check_shard_set(const std::vector<ShardData>& shards, const std::string& version,
                     const std::vector<std::string>& laws) {
  if (shards.empty()) throw InputError("merge: no shard outputs given");
  const ShardData& first = shards.front();
  std::map<int, const ShardData*> by_index;
  for (const auto& shard : shards) {
    const std::string path = shard_path(shard.folder);
    const ShardSource& s = shard.source;
    if (s.lawrun_version != version) {
      throw InputError(fmt::format("{}: written by lawrun {}, this is lawrun {}: run every shard with one lawrun", path,
                                   s.lawrun_version, version));
    }
    if (s.laws != laws) {
      throw InputError(fmt::format("{}: written by a lawrun with other laws compiled in: run every shard with one lawrun",
                                   path));
    }
    if (s.scenario_text != first.source.scenario_text || s.scenario_path != first.source.scenario_path) {
      throw InputError(fmt::format("{}: cut from scenario file {}, {} from {} (or another version of it): the shards "
                                   "of one merge must come from one scenario file",
                                   path, s.scenario_path, shard_path(first.folder), first.source.scenario_path));
    }
    if (s.derivation_path != first.source.derivation_path || s.derivation_text != first.source.derivation_text) {
      throw InputError(fmt::format("{}: quotes another derivation report than {}", path, shard_path(first.folder)));
    }
    if (shard.spec.count != first.spec.count || shard.total_runs != first.total_runs ||
        shard.total_region_starts != first.total_region_starts) {
      throw InputError(fmt::format("{}: shard {} of another split than {} (shard {})", path, shard.spec.text(),
                                   shard_path(first.folder), first.spec.text()));
    }
    const auto [it, inserted] = by_index.emplace(shard.spec.index, &shard);
    if (!inserted) {
      throw InputError(fmt::format("{}: shard {} is given twice (also {})", path, shard.spec.text(),
                                   shard_path(it->second->folder)));
    }
  }
  for (int k = 1; k <= first.spec.count; ++k) {
    if (by_index.count(k) == 0) {
      throw InputError(fmt::format("merge: shard {}/{} is missing (given: {} of {})", k, first.spec.count,
                                   by_index.size(), first.spec.count));
    }
  }
}

MergedResults merge_results(const std::vector<ShardData>& shards, const std::vector<PlannedRun>& runs,
                            const std::vector<RegionJob>& region_jobs) {
  const std::size_t total_starts = region_start_count(region_jobs);
  MergedResults merged;
  merged.outcomes.resize(runs.size());
  merged.csv_files.resize(runs.size());
  std::vector<bool> have_run(runs.size(), false);
  std::vector<RegionCell> cells(total_starts);
  std::vector<bool> have_cell(total_starts, false);
  for (const auto& shard : shards) {
    const std::string path = shard_path(shard.folder);
    if (shard.total_runs != runs.size() || shard.total_region_starts != total_starts) {
      throw InputError(fmt::format("{}: {} runs and {} region starts, the scenario file plans {} and {}", path,
                                   shard.total_runs, shard.total_region_starts, runs.size(), total_starts));
    }
    for (const auto& run : shard.runs) {
      if (run.index >= runs.size() || !shard.spec.holds(run.index) || have_run[run.index]) {
        throw InputError(fmt::format("{}: run {} does not belong to shard {}", path, run.index, shard.spec.text()));
      }
      if (run.stem != runs[run.index].stem) {
        throw InputError(fmt::format("{}: run {} is {}, the scenario file's plan has {} there", path, run.index,
                                     run.stem, runs[run.index].stem));
      }
      if (const char* what = misshapen(run.outcome, *runs[run.index].law)) {
        throw InputError(fmt::format("{}: run {} ({}): its results do not match {} of law '{}'", path, run.index,
                                     run.stem, what, runs[run.index].law->name));
      }
      const fs::path csv = fs::path(shard.folder) / (run.stem + ".csv");
      if (!fs::is_regular_file(csv)) throw InputError(fmt::format("{}: missing (a shard's trajectory)", csv.string()));
      merged.outcomes[run.index] = run.outcome;
      merged.csv_files[run.index] = csv.string();
      have_run[run.index] = true;
    }
    for (const auto& c : shard.cells) {
      const std::size_t global = runs.size() + c.index;
      if (c.index >= total_starts || !shard.spec.holds(global) || have_cell[c.index]) {
        throw InputError(fmt::format("{}: region start {} does not belong to shard {}", path, c.index, shard.spec.text()));
      }
      cells[c.index] = c.cell;
      have_cell[c.index] = true;
    }
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!have_run[i]) throw InputError(fmt::format("merge: no shard has the results of run {}", runs[i].stem));
  }
  std::size_t next = 0;
  for (const auto& job : region_jobs) {
    RegionResult result;
    for (std::size_t s = 0; s < job.starts.size(); ++s, ++next) {
      if (!have_cell[next]) {
        throw InputError(fmt::format("merge: no shard has the verdict of start {} of {}", s, job.stem));
      }
      result.cells.push_back(cells[next]);
    }
    merged.regions.push_back(std::move(result));
  }
  return merged;
}

}  // namespace lawrun
