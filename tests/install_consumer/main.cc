// Steps a bundled model through the installed library and checks that the
// foil plugins act (the flag turns in the stream).
#include <cmath>
#include <cstdio>

#include "plugins/host/simulation.h"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  auto sim = finwing::Simulation::Load(argv[1]);
  for (int i = 0; i < 2000; ++i) sim->Step();
  const double angle = sim->data()->qpos[0];
  std::printf("flag angle after 1 s: %.4f rad\n", angle);
  return std::fabs(angle - 0.3) > 1e-3 ? 0 : 1;
}
