// What lawsim prints of a run: the JSON document (--json) or the text summary, and the list of
// the registry's laws (--list-laws).
#pragma once

#include <optional>

#include "lawsim/request.hpp"
#include "simulation/summary.hpp"

namespace lawsim_cli {

struct WallTime {
  int runs;
  double mean_s;
  double min_s;
};

void print_json(const Request& r, const lawsim::Summary& s, const std::optional<WallTime>& wall);
void print_text(const Request& r, const lawsim::Summary& s, const std::optional<WallTime>& wall);
void list_laws(const LawList& laws);

}  // namespace lawsim_cli
