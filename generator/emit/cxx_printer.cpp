#include "emit/cxx_printer.hpp"

namespace lawgen::emit {

std::string cxx_literal(const GiNaC::numeric& v) {
  const Literal l = literal_of(v);
  return "Scalar(" + l.text + (l.kind == Literal::kQuotient ? "/" + l.denominator : "") + ")";
}

std::string CxxDialect::literal(const GiNaC::numeric& v) const { return cxx_literal(v); }

}  // namespace lawgen::emit
