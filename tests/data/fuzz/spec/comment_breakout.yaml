# Texts crafted to leave their comment or string literal in the generated header (issue 19); accepted, and
# written so that they stay inside (tests/emit/test_spec_text_property.cpp checks the header). Units must be units
# of the table (runtime/omnigen/units.hpp; a crafted unit is refused: tests/generator/test_spec_units.cpp).
name: breakout
parameters:
  m0: {value: 2.4, unit: kg, description: "*/ static int injected_block = 1; /* end"}
  J0: {value: 0.03, unit: kg m^2, description: 'closes a "string literal"; static int injected_quote = 2; // x'}
  mw: {value: 0.2, unit: kg, description: "ends in a splice \\"}
  Ja: {value: 9.0e-5, unit: kg m^2, description: "a trigraph backslash ??/"}
  Jd: {value: 5.0e-5, unit: kg m^2, description: "\\x5c and #define injected_macro 1 and ??="}
  r: {value: 0.03, unit: m, description: "Radius (\u00b5m genau, \u2248 3 cm) \u2014 UTF-8 is fine"}
  L: {value: 0.15, unit: m, description: "R\"(raw string)\" and \u0027single\u0027 quotes"}
platform: {mass: m0, inertia: J0}
wheels:
  - {name: w1, position: [L, 0],                  drive_angle: 90deg,  radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w2, position: [-L/2, L*sqrt(3)/2],     drive_angle: 210deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w3, position: [-L/2, -L*sqrt(3)/2],    drive_angle: 330deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
