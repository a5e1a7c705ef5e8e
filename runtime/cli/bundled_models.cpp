#include "bundled_models.hpp"

#include "borisov2015_mecanum.hpp"
#include "borisov2015_mecanum_chaplygin.hpp"
#include "borisov2015_mecanum_pseudoinverse.hpp"
#include "hex6.hpp"
#include "hex6_chaplygin.hpp"
#include "hex6_pseudoinverse.hpp"
#include "kiwi3.hpp"
#include "kiwi3_chaplygin.hpp"
#include "kiwi3_pseudoinverse.hpp"
#include "omni4_x.hpp"
#include "omni4_x_chaplygin.hpp"
#include "omni4_x_pseudoinverse.hpp"
#include "sphere_fig8b.hpp"
#include "zeidis2019.hpp"
#include "zeidis2019_chaplygin.hpp"
#include "zeidis2019_pseudoinverse.hpp"

namespace omnigen {

// One spec's three formalisms, in the order omnisim list shows them.
#define OMNISIM_BUNDLED(S) \
  OMNIGEN_ANY_PLANE_MODEL(S), OMNIGEN_ANY_CHAPLYGIN_MODEL(S##_chaplygin, #S), OMNIGEN_ANY_CHAPLYGIN_MODEL(S##_pseudoinverse, #S)

const std::vector<AnyModel>& bundled_models() {
  static const std::vector<AnyModel> models = {OMNISIM_BUNDLED(borisov2015_mecanum), OMNISIM_BUNDLED(hex6),
                                               OMNISIM_BUNDLED(kiwi3), OMNISIM_BUNDLED(omni4_x),
                                               OMNISIM_BUNDLED(zeidis2019),
                                               // the vehicle on a sphere (issue 7): quasi-velocities only
                                               OMNIGEN_ANY_QUASI_MODEL(sphere_fig8b)};
  return models;
}

}  // namespace omnigen
