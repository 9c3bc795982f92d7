#pragma once
// The small study file the planner's unit tests start from (256-monomer BCCAs, two samples, one
// filling factor, two radii, two velocities), written to a temporary file of the test's own.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace dustagg::test {

inline std::string small_study_text(const std::string& name, int seed) {
  return "\n[study]\nname = \"" + name + "\"\nseed = " + std::to_string(seed) +
         "\nsamples = 2\nbcca_monomers = 256\nmaterial_preset = \"ice\"\n"
         "[grid]\nfilling_factors = [0.5]\nvelocities_m_per_s = [2.0, 12.0]\n[grid.radii_r1]\n\"0.5\" = [5, 6]\n"
         "[preparation]\nstrain_rate = 1e-3\nrelax_fast = true\n"
         "[collision]\nend_coefficient = 200\n";
}

// DIR/dustagg_PREFIX_PID_NAME.toml holding `text`; returns its path.
inline std::string write_small_study(const std::string& prefix, const std::string& name, const std::string& text) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("dustagg_" + prefix + "_" + std::to_string(::getpid()) + "_" + name + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace dustagg::test
