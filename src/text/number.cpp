// The prose number formatter (number.hpp).
#include "text/number.hpp"

#include <locale>
#include <sstream>

namespace chanfrac::text {

std::string significant(double v, int digits) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(digits < 1 ? 1 : digits);
  s << v;
  return s.str();
}

}  // namespace chanfrac::text
