// Measures where the generation's placement (loading/generation.cpp) fails: for each
// radius ratio and solid fraction given, the counts in [--from, --to] (or the --counts listed)
// for which some seed in 1..--seeds places every sphere. The scene's jamming refusal
// (kJamming in solver/io/scene.cpp) is set from these results (docs/scenes.md); this is a
// measurement tool, not a test (large counts take minutes).
//
//   pendular_generation_jamming --seeds 20 --from 2 --to 200 1:0.30 1.05:0.31 1.1:0.32
//   pendular_generation_jamming --seeds 2 --counts 30000,300000 1:0.29 1.1:0.31
#include "loading/generation.hpp"
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  int seeds = 20;
  long from = 2, to = 200;
  std::vector<long> counts;
  std::vector<std::pair<double, double>> cases; // radius ratio, solid fraction
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) {
      seeds = std::atoi(argv[++i]);
    } else if (a == "--from" && i + 1 < argc) {
      from = std::atol(argv[++i]);
    } else if (a == "--to" && i + 1 < argc) {
      to = std::atol(argv[++i]);
    } else if (a == "--counts" && i + 1 < argc) {
      std::stringstream s(argv[++i]);
      for (std::string n; std::getline(s, n, ',');) counts.push_back(std::atol(n.c_str()));
    } else if (const auto colon = a.find(':'); colon != std::string::npos) {
      cases.emplace_back(std::atof(a.substr(0, colon).c_str()),
                         std::atof(a.substr(colon + 1).c_str()));
    } else {
      std::fprintf(stderr,
                   "usage: %s [--seeds S] [--from N --to M | --counts N,M,...] "
                   "RATIO:FRACTION...\n",
                   argv[0]);
      return 2;
    }
  }
  if (counts.empty())
    for (long n = from; n <= to; ++n) counts.push_back(n);
  for (const auto& [ratio, fraction] : cases) {
    std::printf("radius ratio %g, solid fraction %g, seeds 1-%d: counts placed by some seed:",
                ratio, fraction, seeds);
    long placed_counts = 0;
    for (const long n : counts) {
      int placed = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        pendular::Simulation sim;
        pendular::loading::GenerationParams g;
        g.count = n;
        g.seed = std::uint64_t(seed);
        g.radius_min = 1.75e-5;
        g.radius_max = 1.75e-5 * ratio;
        g.solid_fraction = fraction;
        try {
          pendular::loading::generate_cloud(sim, g);
          ++placed;
        } catch (const std::exception&) {
        }
      }
      if (placed) {
        std::printf(" %ld (%d)", n, placed);
        ++placed_counts;
      }
    }
    std::printf("%s\n", placed_counts ? "" : " none");
    std::fflush(stdout);
  }
  return 0;
}
