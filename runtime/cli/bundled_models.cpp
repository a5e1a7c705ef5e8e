#include "bundled_models.hpp"

#include "borisov2015_mecanum.hpp"
#include "hex6.hpp"
#include "kiwi3.hpp"
#include "omni4_x.hpp"
#include "zeidis2019.hpp"

namespace omnigen {

const std::vector<AnyModel>& bundled_models() {
  static const std::vector<AnyModel> models = {
      OMNIGEN_ANY_QUASI_MODEL(borisov2015_mecanum), OMNIGEN_ANY_QUASI_MODEL(hex6), OMNIGEN_ANY_QUASI_MODEL(kiwi3),
      OMNIGEN_ANY_QUASI_MODEL(omni4_x), OMNIGEN_ANY_QUASI_MODEL(zeidis2019)};
  return models;
}

}  // namespace omnigen
