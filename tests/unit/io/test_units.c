/* Unit conversion (src/input/units.c): SI values of the units engineers type
 * and the three UDUNITS-2 traps (docs/user/input.md):
 *   1. Hz and rps are revolutions per second for a rotational speed
 *      ("11 Hz" = 69.115 rad/s, not 11), rpm revolutions per minute;
 *   2. "deg" is known (an alias added to UDUNITS-2);
 *   3. degC and degF are offset units: "40 degC" = 313.15 K (never the
 *      expression "40 K @ 6.8" UDUNITS-2 makes of the whole text). */
#include "input/input_impl.h"
#include "test.h"

static tpjb_units *U;
static tpjb_ctx *C;

static double conv(const char *text, tpjb_quantity kind) {
  double v = NAN;
  int st = tpjb_units_convert(U, text, kind, &v, C);
  if (st) {
    fprintf(stderr, "convert '%s': %s\n", text, tpjb_ctx_message(C));
    return NAN;
  }
  return v;
}

/* Conversion fails with TPJB_ERR_INPUT and exactly this message. */
static void fails(const char *text, tpjb_quantity kind, const char *message) {
  double v = 123.0;
  tpjb_ctx_clear(C);
  CHECK_STATUS(tpjb_units_convert(U, text, kind, &v, C), TPJB_ERR_INPUT);
  CHECK_STR(tpjb_ctx_message(C), message);
  CHECK(v == 123.0); /* output untouched */
}

#define SI(text, kind, ref) CHECK_CLOSE(conv(text, kind), (ref), 1e-12, 0.0)

int main(void) {
  const double pi = TPJB_PI;
  CHECK_STATUS(tpjb_ctx_create(NULL, &C), TPJB_SUCCESS);
  CHECK_STATUS(tpjb_units_create(C, &U), TPJB_SUCCESS);
  if (!U) return test_report("test_units");

  /* bare numbers are SI */
  SI("0.5", TPJB_QTY_NONE, 0.5);
  SI("  -3e7  ", TPJB_QTY_STIFFNESS, -3e7);
  SI("100", TPJB_QTY_LENGTH, 100.0);
  SI("1.5", TPJB_QTY_ANGLE, 1.5); /* rad */

  /* trap 1: rotational speeds */
  SI("11 Hz", TPJB_QTY_SPEED, 2 * pi * 11);
  SI("11 rps", TPJB_QTY_SPEED, 2 * pi * 11);
  SI("11 rev/s", TPJB_QTY_SPEED, 2 * pi * 11);
  SI("8000 rpm", TPJB_QTY_SPEED, 8000 * 2 * pi / 60);
  SI("8000 RPM", TPJB_QTY_SPEED, 8000 * 2 * pi / 60);
  SI("8000 rev/min", TPJB_QTY_SPEED, 8000 * 2 * pi / 60);
  SI("60 1/min", TPJB_QTY_SPEED, 2 * pi);
  SI("1 1/s", TPJB_QTY_SPEED, 2 * pi);
  SI("0.2 kHz", TPJB_QTY_SPEED, 2 * pi * 200);
  SI("69.115 rad/s", TPJB_QTY_SPEED, 69.115);
  SI("360 deg/s", TPJB_QTY_SPEED, 2 * pi);
  SI("20", TPJB_QTY_SPEED, 20.0); /* bare: rad/s */
  CHECK_CLOSE(conv("11 Hz", TPJB_QTY_SPEED), 69.115038, 1e-7, 0.0);

  /* trap 2: degrees */
  SI("90 deg", TPJB_QTY_ANGLE, pi / 2);
  SI("90 degree", TPJB_QTY_ANGLE, pi / 2);
  SI("90 degrees", TPJB_QTY_ANGLE, pi / 2);
  SI("90 arc_degree", TPJB_QTY_ANGLE, pi / 2);
  SI("-90deg", TPJB_QTY_ANGLE, -pi / 2);
  SI("2 rad", TPJB_QTY_ANGLE, 2.0);
  SI("1 rev", TPJB_QTY_ANGLE, 2 * pi);
  CHECK_CLOSE(conv("360 deg", TPJB_QTY_ANGLE), 2 * pi, 1e-14, 0.0);

  /* trap 3: offset temperature units */
  SI("40 degC", TPJB_QTY_TEMPERATURE, 313.15);
  SI("40degC", TPJB_QTY_TEMPERATURE, 313.15);
  SI("-40 degC", TPJB_QTY_TEMPERATURE, 233.15);
  SI("104 degF", TPJB_QTY_TEMPERATURE, 313.15);
  SI("-40 degF", TPJB_QTY_TEMPERATURE, 233.15);
  SI("313.15 K", TPJB_QTY_TEMPERATURE, 313.15);
  SI("40 °C", TPJB_QTY_TEMPERATURE, 313.15);
  SI("40 celsius", TPJB_QTY_TEMPERATURE, 313.15);
  SI("0 degC", TPJB_QTY_TEMPERATURE, 273.15);
  /* ... and as a difference the offset goes */
  SI("10 degC", TPJB_QTY_TEMPERATURE_DIFFERENCE, 10.0);
  SI("18 degF", TPJB_QTY_TEMPERATURE_DIFFERENCE, 10.0);
  SI("10 K", TPJB_QTY_TEMPERATURE_DIFFERENCE, 10.0);

  /* the units of the cases */
  SI("56 mm", TPJB_QTY_LENGTH, 0.056);
  SI("200 um", TPJB_QTY_LENGTH, 200e-6);
  SI("200 µm", TPJB_QTY_LENGTH, 200e-6);
  SI("0.124 mm", TPJB_QTY_LENGTH, 0.124e-3);
  SI("2 in", TPJB_QTY_LENGTH, 0.0508);
  SI("22 cSt", TPJB_QTY_KINEMATIC_VISCOSITY, 22e-6);
  SI("22 mm^2/s", TPJB_QTY_KINEMATIC_VISCOSITY, 22e-6);
  SI("0.02 Pa s", TPJB_QTY_DYNAMIC_VISCOSITY, 0.02);
  SI("0.02 Pa.s", TPJB_QTY_DYNAMIC_VISCOSITY, 0.02);
  SI("20 mPa s", TPJB_QTY_DYNAMIC_VISCOSITY, 0.02);
  SI("20 cP", TPJB_QTY_DYNAMIC_VISCOSITY, 0.02);
  SI("3e7 N/m", TPJB_QTY_STIFFNESS, 3e7);
  SI("30 N/um", TPJB_QTY_STIFFNESS, 3e7);
  SI("879 kg/m^3", TPJB_QTY_DENSITY, 879.0);
  SI("0.879 g/cm^3", TPJB_QTY_DENSITY, 879.0);
  SI("1962 J/(kg K)", TPJB_QTY_SPECIFIC_HEAT, 1962.0);
  SI("0.132 W/(m K)", TPJB_QTY_CONDUCTIVITY, 0.132);
  SI("6.4e-4 1/K", TPJB_QTY_INVERSE_TEMPERATURE, 6.4e-4);
  SI("2e-8 1/Pa", TPJB_QTY_INVERSE_PRESSURE, 2e-8);
  SI("2e-3 1/bar", TPJB_QTY_INVERSE_PRESSURE, 2e-8);
  SI("211 GPa", TPJB_QTY_MODULUS, 211e9);
  SI("1.5 bar", TPJB_QTY_PRESSURE, 1.5e5);
  SI("5 kN", TPJB_QTY_FORCE, 5000.0);
  SI("0.72 kg", TPJB_QTY_MASS, 0.72);
  SI("3.75e-4 m^3/s", TPJB_QTY_FLOW, 3.75e-4);
  SI("22.5 l/min", TPJB_QTY_FLOW, 3.75e-4);
  SI("50 %", TPJB_QTY_NONE, 0.5);

  /* explicit SI units for values no kind covers */
  {
    double v = 0.0;
    CHECK_STATUS(
        tpjb__units_convert_to(U, "1e-5 1/K^2", "1/K^2", "value", &v, C),
        TPJB_SUCCESS);
    CHECK_CLOSE(v, 1e-5, 1e-12, 0.0);
  }

  /* wrong dimension, unknown units, non-numbers */
  fails("1 kg", TPJB_QTY_LENGTH,
        "expected a length (SI unit m), got unit 'kg'");
  fails("11 Hz", TPJB_QTY_ANGLE,
        "expected an angle (SI unit rad), got unit 'Hz'");
  fails("20 m/s", TPJB_QTY_SPEED,
        "expected a rotational speed (SI unit rad/s), got unit 'm/s'");
  fails("40 degC", TPJB_QTY_PRESSURE,
        "expected a pressure (SI unit Pa), got unit 'degC'");
  fails("40 Pa", TPJB_QTY_TEMPERATURE,
        "expected a temperature (SI unit K), got unit 'Pa'");
  fails("3 furlongz", TPJB_QTY_LENGTH,
        "expected a length (SI unit m), got unknown unit 'furlongz'");
  fails("5 mm @ 3", TPJB_QTY_LENGTH,
        "unit 'mm @ 3' has an origin (an offset unit); not allowed for a "
        "length");
  fails("abc", TPJB_QTY_LENGTH,
        "expected a number with an optional unit, got 'abc'");
  fails("mm", TPJB_QTY_LENGTH,
        "expected a number with an optional unit, got 'mm'");
  fails("", TPJB_QTY_LENGTH,
        "expected a number with an optional unit, got an empty value");
  fails("nan", TPJB_QTY_LENGTH, "must be a finite number, got 'nan'");
  fails(".nan", TPJB_QTY_NONE, "must be a finite number, got '.nan'");
  fails("-.inf", TPJB_QTY_FORCE, "must be a finite number, got '-.inf'");
  fails("inf mm", TPJB_QTY_LENGTH, "must be a finite number, got 'inf mm'");
  fails("1e999", TPJB_QTY_LENGTH, "must be a finite number, got '1e999'");
  fails("1e308 km", TPJB_QTY_LENGTH,
        "must be finite, got 1e+308 km (overflow in SI units)");
  /* decimal spellings only (issue 16 item 9): strtod would read 0x10 as
   * 16 and 0x1p3 as 8; YAML 1.1 reads 010 as 8, 0o10 and 0b10 as 8, 2 */
  static const char *const HEX =
      "is not a decimal number (hexadecimal, octal and binary spellings are "
      "not accepted)";
  const char *nondecimal[] = {"0x10", "0X1F mm", "-0x1p3", "0o17", "0b101"};
  for (int i = 0; i < 5; i++) {
    char want[200];
    snprintf(want, sizeof want, "'%s' %s", nondecimal[i], HEX);
    fails(nondecimal[i], TPJB_QTY_LENGTH, want);
  }
  fails("010", TPJB_QTY_LENGTH,
        "'010': a number with a leading zero is ambiguous (YAML reads it as "
        "octal); write it without the leading zero");
  fails("4.9e-324", TPJB_QTY_LENGTH,
        "'4.9e-324' is below the smallest normal double (2.22507e-308); "
        "write 0 or a larger value");
  {
    /* still decimal: a zero, a leading point, "0 bar", an exponent */
    const char *ok[] = {"0", "0.5", ".5", "-0.0", "1.5e-3", "0bar", "0 bar"};
    const double want[] = {0, 0.5, 0.5, 0, 1.5e-3, 0, 0};
    for (int i = 0; i < 7; i++) {
      double v = -1;
      CHECK_STATUS(tpjb_units_convert(U, ok[i], TPJB_QTY_PRESSURE, &v, C),
                   TPJB_SUCCESS);
      CHECK(v == want[i]);
    }
  }

  /* a bare number needs no unit system */
  {
    double v = 0.0;
    CHECK_STATUS(tpjb_units_convert(NULL, "2.5", TPJB_QTY_LENGTH, &v, C),
                 TPJB_SUCCESS);
    CHECK(v == 2.5);
  }
  CHECK_STR(tpjb__units_kind_name(TPJB_QTY_SPEED), "rotational speed");
  CHECK_STR(tpjb__units_si_symbol(TPJB_QTY_DENSITY), "kg/m^3");

  tpjb_units_destroy(&U);
  CHECK(U == NULL);
  tpjb_units_destroy(&U); /* NULL is fine */
  tpjb_ctx_destroy(&C);
  return test_report("test_units");
}
