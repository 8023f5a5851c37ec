#include "aerobat/control/controller.h"

namespace aerobat::control {

const io::NameTable<ControllerLaw>& controller_law_names() {
  static const io::NameTable<ControllerLaw> table = {{"backstepping", ControllerLaw::kBackstepping},
                                                     {"lqr", ControllerLaw::kLqr}};
  return table;
}

const char* to_string(ControllerLaw law) { return io::name_of(controller_law_names(), law).c_str(); }

}  // namespace aerobat::control
