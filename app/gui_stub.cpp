// Built with SCAFFOLD_BUILD_UI=OFF (e.g. the sanitizer build): headless commands only.
#include <iostream>

#include "app/cli_common.h"

namespace scaffold::app {
int runWorkstation(int, char**) {
  std::cerr << "scaffold: this build has no workstation (configured with SCAFFOLD_BUILD_UI=OFF); see scaffold --help\n";
  return kExitBadInput;
}
}  // namespace scaffold::app
namespace scaffold::app {
int runScreenshot(int, char**) {
  std::cerr << "scaffold screenshot: this build has no workstation (configured with SCAFFOLD_BUILD_UI=OFF)\n";
  return kExitBadInput;
}
}  // namespace scaffold::app

namespace scaffold::app {
std::unique_ptr<QCoreApplication> headlessApplication(int& argc, char** argv, bool) {
  return std::make_unique<QCoreApplication>(argc, argv);  // no figure writer: reports say so
}
}  // namespace scaffold::app
