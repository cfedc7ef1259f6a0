#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "aerie/experiment/grid.hpp"

namespace aerie::experiment {
namespace {

TEST(Grid, ParsesFactorsAndSeeds) {
  const Factor f = parse_factor("SWARM_SIZE=8,16,32");
  EXPECT_EQ(f.name, "SWARM_SIZE");
  EXPECT_EQ(f.values, (std::vector<std::string>{"8", "16", "32"}));
  EXPECT_EQ(parse_seeds("1-4"), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(parse_seeds("7,2-3,10"), (std::vector<std::uint64_t>{7, 2, 3, 10}));
  EXPECT_EQ(parse_seeds("5"), (std::vector<std::uint64_t>{5}));
}

TEST(Grid, RefusesBadFactorsAndSeeds) {
  for (const char* bad : {"SIZE", "=1,2", "9X=1", "A-B=1", "N=1,,2", "N=1,1", "N="}) {
    EXPECT_THROW(parse_factor(bad), std::invalid_argument) << bad;
  }
  for (const char* bad : {"", "a", "3-1", "1-", "-2", "1,1", "1-3,2", "0-2000000"}) {
    EXPECT_THROW(parse_seeds(bad), std::invalid_argument) << bad;
  }
  try {
    parse_seeds("1-3,x");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "seeds '1-3,x': 'x' is not a whole number");
  }
}

TEST(Grid, ExpandsTheFullGridFirstFactorSlowest) {
  const std::vector<PlannedRun> runs =
      expand({parse_factor("A=1,2"), parse_factor("B=x,y,z")}, parse_seeds("1-2"));
  ASSERT_EQ(runs.size(), 2U * 3U * 2U);
  EXPECT_EQ(runs[0].folder, "runs/A=1+B=x/seed-1");
  EXPECT_EQ(runs[1].folder, "runs/A=1+B=x/seed-2");
  EXPECT_EQ(runs[2].folder, "runs/A=1+B=y/seed-1");
  EXPECT_EQ(runs[11].folder, "runs/A=2+B=z/seed-2");
  EXPECT_EQ(runs[11].point_index, 5U);
  EXPECT_EQ(runs[11].seed, 2U);
  std::set<std::string> folders;
  for (const PlannedRun& r : runs) folders.insert(r.folder);
  EXPECT_EQ(folders.size(), runs.size());
  EXPECT_THROW(expand({parse_factor("A=1"), parse_factor("A=2")}, {1}), std::invalid_argument);
  EXPECT_THROW(expand({parse_factor("A=1")}, {}), std::invalid_argument);
  // No factor: one point, the seeds.
  const std::vector<PlannedRun> seeds_only = expand({}, {3, 4});
  ASSERT_EQ(seeds_only.size(), 2U);
  EXPECT_EQ(seeds_only[1].folder, "runs/all/seed-4");
}

TEST(Grid, FolderNamesEscapeWhatAPathOrShellWouldMisread) {
  EXPECT_EQ(point_folder({{"W", "-0.5"}, {"N", "a/b c"}}), "W=-0.5+N=a%2Fb%20c");
  // Distinct values stay distinct: '%' itself is escaped.
  EXPECT_NE(point_folder({{"N", "%2F"}}), point_folder({{"N", "/"}}));
}

}  // namespace
}  // namespace aerie::experiment
