#include "emit/c_printer.hpp"

namespace lawgen::emit {

std::string CDialect::literal(const GiNaC::numeric& v) const {
  const Literal l = literal_of(v);
  const bool f = s_ == CScalar::kFloat;
  std::string s;
  switch (l.kind) {
    case Literal::kInteger: s = l.text + (f ? ".0f" : ".0"); break;
    // A decimal that is exactly a double rounds to float as the double does.
    case Literal::kExact: s = l.text + (f ? "f" : ""); break;
    case Literal::kQuotient: s = (f ? "(float)(" : "(") + l.text + "/" + l.denominator + ")"; break;
    case Literal::kRounded: s = (f ? "(float)" : "") + l.text; break;
  }
  // A negative constant is one token wherever it lands (x - (-1.0), never x - -1.0).
  return v.is_negative() ? "(" + s + ")" : s;
}

std::string c_constant(double v, CScalar s) { return (s == CScalar::kFloat ? "(float)" : "") + double_literal(v); }

}  // namespace lawgen::emit
