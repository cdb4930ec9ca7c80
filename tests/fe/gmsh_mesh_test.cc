// gmsh sets OpenMP's thread count to its own option (General.NumThreads, 1 by default) when it
// starts and when it meshes. A scene meshes before its SPH run (the platform scenes check their
// superelement's .geo), so the count must survive the mesher, or the SPH runs on one thread.
#include <seiche/fe/gmsh_mesh.h>

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdlib>
#include <filesystem>

TEST(GmshMesh, KeepsTheOpenMPThreadCount)
{
  const char *source = std::getenv("SEICHE_SOURCE_DIR");
  ASSERT_NE(source, nullptr) << "SEICHE_SOURCE_DIR is not set (CTest sets it)";
  const std::filesystem::path geo =
    std::filesystem::path(source) / "tests/fe/kirsch_quarter_plate.geo";
  omp_set_num_threads(3);
  const seiche::fe::PhysicalGroups groups =
    seiche::fe::check_physical_groups(geo, 2, {{"mesh_size", 0.5}});
  EXPECT_FALSE(groups.boundaries.empty());
  EXPECT_EQ(omp_get_max_threads(), 3);
}
