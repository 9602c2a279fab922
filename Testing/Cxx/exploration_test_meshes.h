// Small tetrahedral meshes for the exploration tests, built in code.
#ifndef toporecon_exploration_test_meshes_h
#define toporecon_exploration_test_meshes_h

#include "exploration/tet_mesh.h"

#include <algorithm>
#include <array>
#include <vector>

namespace tcr_test
{
/// The unit cube cut into n^3 cubes, each into the 6 Kuhn (Freudenthal) tetrahedra along its
/// main diagonal. The mesh is invariant under permutations of the axes. Vertex (i, j, k) has
/// index i + (n + 1) (j + (n + 1) k).
inline tcr::TetMesh grid_tet_mesh(int n)
{
  tcr::TetMesh mesh;
  const int m = n + 1;
  auto id = [m](int i, int j, int k) { return i + m * (j + m * k); };
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        mesh.points.push_back({ double(i) / n, double(j) / n, double(k) / n });
        const bool boundary = i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
        mesh.seed.push_back(boundary ? 0 : -1);
        mesh.curveLoop.push_back(-1);
      }
    }
  }
  int perm[3] = { 0, 1, 2 };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        std::sort(perm, perm + 3);
        do
        {
          std::array<int, 3> c = { i, j, k };
          std::array<int, 4> tet;
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[perm[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          if (tcr::tet_volume(mesh.points[tet[0]], mesh.points[tet[1]], mesh.points[tet[2]],
                mesh.points[tet[3]]) < 0)
          {
            std::swap(tet[2], tet[3]);
          }
          mesh.tets.push_back(tet);
        } while (std::next_permutation(perm, perm + 3));
      }
    }
  }
  return mesh;
}
}

#endif
