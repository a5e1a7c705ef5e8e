#include "bundled_models.hpp"

#include "borisov2015_mecanum.hpp"
#include "hex6.hpp"
#include "kiwi3.hpp"
#include "omni4_x.hpp"
#include "sphere_fig8b.hpp"
#include "zeidis2019.hpp"

namespace omnigen {

const std::vector<AnyModel>& bundled_models() {
  static const std::vector<AnyModel> models = {
      OMNIGEN_ANY_QUASI_MODEL(borisov2015_mecanum), OMNIGEN_ANY_QUASI_MODEL(hex6), OMNIGEN_ANY_QUASI_MODEL(kiwi3),
      OMNIGEN_ANY_QUASI_MODEL(omni4_x), OMNIGEN_ANY_QUASI_MODEL(zeidis2019),
      OMNIGEN_ANY_QUASI_MODEL(sphere_fig8b)};  // the vehicle on a sphere (issue 7): states omega1..3, gamma1..3
  return models;
}

}  // namespace omnigen
