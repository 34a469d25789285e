#include "flowcert/kernel/certified/certified_log.h"

#include <mpfr.h>

namespace flowcert {

void half_log_enclosure(const Rational& s, double& lower, double& upper) {
  mpfr_t x, y;
  mpfr_inits2(80, x, y, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(x, s.get_mpq_t(), MPFR_RNDD);
  mpfr_log(y, x, MPFR_RNDD);
  lower = mpfr_get_d(y, MPFR_RNDD) / 2;  // division by 2 is exact
  mpfr_set_q(x, s.get_mpq_t(), MPFR_RNDU);
  mpfr_log(y, x, MPFR_RNDU);
  upper = mpfr_get_d(y, MPFR_RNDU) / 2;
  mpfr_clears(x, y, static_cast<mpfr_ptr>(nullptr));
}

}  // namespace flowcert
