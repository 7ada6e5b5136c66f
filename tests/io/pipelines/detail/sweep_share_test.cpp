/// How the ranks of `mpirun -np N pkmfe sweep` share a grid: the ranks' poses are disjoint, cover
/// exactly the poses one process would compute (all, or the first max_poses of those left),
/// and are interleaved; a point sent between ranks arrives bit for bit (NaN, infinities,
/// subnormals, missing frequencies, every status and flag).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/pipelines/detail/sweep_share.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>

namespace pkmfe::detail {
namespace {

/// The bits of a double (NaN compares unequal to itself).
std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(SweepShare, RanksCoverTheRunOncePerPose) {
  const int n = 50;
  const std::set<int> earlier = {0, 3, 4, 17, 49};
  for (int count : {1, 2, 3, 7}) {
    for (int max_poses : {0, 1, 5, 44, 45, 100}) {
      std::vector<int> owner(n, -1);
      for (int r = 0; r < count; ++r) {
        const std::set<int> skip = poses_not_of_rank(n, earlier, max_poses, r, count);
        for (int i = 0; i < n; ++i)
          if (!skip.count(i)) {
            EXPECT_EQ(owner[i], -1) << "pose " << i << " dealt twice";
            owner[i] = r;
          }
      }
      // One process computes the first max_poses poses not done (all when 0), in index order.
      int k = 0;
      for (int i = 0; i < n; ++i) {
        if (earlier.count(i)) {
          EXPECT_EQ(owner[i], -1) << "pose " << i << " was done before";
          continue;
        }
        const bool in_run = max_poses == 0 || k < max_poses;
        EXPECT_EQ(owner[i], in_run ? k % count : -1)
            << "pose " << i << ", " << count << " ranks, max_poses " << max_poses;
        ++k;
      }
    }
  }
}

TEST(SweepShare, PointsArriveBitForBit) {
  const SweepGrid grid{{0.0, 0.3, 0.1}, {0.0, 0.1, 0.1}, {-0.5, -0.5, 0.1}, {0.0, 0.5}};
  SweepShare share;
  share.exit_code = 0;
  share.threads = 3;
  share.systems_built = 4;
  share.rebuilds = 1;
  SweepPoint a;  // computed, awkward numbers
  a.index = 5;
  a.reachable = true;
  a.status = Status::ok;
  a.singular = true;
  a.message = "quote \" comma , newline \n";
  a.frequencies_hz = VecX(3);
  a.frequencies_hz << 1.0 / 3.0, std::numeric_limits<double>::denorm_min(), 1e300;
  a.kmin = std::nextafter(2.0, 3.0);
  a.kinematics.manipulability = std::numeric_limits<double>::infinity();
  a.kinematics.dexterity = 0.1f;  // exactly a float: may travel as binary32
  a.kinematics.inverse_singular = true;
  SweepPoint b;  // unreachable, nothing computed
  b.index = 0;
  b.reason = "leg 2: out of reach";
  b.status = Status::ok;
  b.kmin = std::numeric_limits<double>::quiet_NaN();
  SweepPoint c;  // failed
  c.index = grid.size() - 1;
  c.reachable = true;
  c.status = Status::ill_conditioned;
  c.message = "ill-conditioned";
  c.kmin = -0.0;
  share.points = {a, b, c};

  const SweepShare got = unpack_share(pack_share(share), grid);
  EXPECT_EQ(got.threads, 3);
  EXPECT_EQ(got.systems_built, 4);
  EXPECT_EQ(got.rebuilds, 1);
  ASSERT_EQ(got.points.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const SweepPoint& p = share.points[k];
    const SweepPoint& q = got.points[k];
    EXPECT_EQ(q.index, p.index);
    EXPECT_EQ(q.reachable, p.reachable);
    EXPECT_EQ(q.status, p.status);
    EXPECT_EQ(q.reason, p.reason);
    EXPECT_EQ(q.message, p.message);
    EXPECT_EQ(q.singular, p.singular);
    ASSERT_EQ(q.frequencies_hz.size(), p.frequencies_hz.size());
    for (Eigen::Index i = 0; i < p.frequencies_hz.size(); ++i)
      EXPECT_EQ(bits(q.frequencies_hz(i)), bits(p.frequencies_hz(i)));
    EXPECT_EQ(bits(q.kmin), bits(p.kmin));
    for (const KinematicMeasureField& f : kinematic_measure_fields())
      EXPECT_EQ(bits(q.kinematics.*f.value), bits(p.kinematics.*f.value)) << f.name;
    EXPECT_EQ(q.kinematics.direct_singular, p.kinematics.direct_singular);
    EXPECT_EQ(q.kinematics.inverse_singular, p.kinematics.inverse_singular);
    EXPECT_EQ(q.kinematics.constraint_singular, p.kinematics.constraint_singular);
    EXPECT_EQ(q.pose.position, grid.pose(p.index).position);  // the pose is the grid's
    EXPECT_EQ(q.rotation_z, grid.rotation_z(p.index));
  }
}

TEST(SweepShare, ErrorsAndStartArrive) {
  SweepShare failed;
  failed.exit_code = 2;
  failed.error = "f.yaml: cannot read model file";
  const SweepShare got = unpack_share(pack_share(failed), SweepGrid{});
  EXPECT_EQ(got.exit_code, 2);
  EXPECT_EQ(got.error, failed.error);
  EXPECT_TRUE(got.points.empty());

  const SweepStart start{true, "sha\ngrid", {1, 4, 9}};
  const SweepStart s = unpack_start(pack_start(start));
  EXPECT_TRUE(s.ok);
  EXPECT_EQ(s.check, start.check);
  EXPECT_EQ(s.earlier, start.earlier);
}

TEST(SweepShare, IndexOutsideTheGridIsRefused) {
  SweepShare share;
  SweepPoint p;
  p.index = 7;
  share.points = {p};
  SweepGrid grid;  // one pose
  EXPECT_THROW(unpack_share(pack_share(share), grid), InputError);
}

}  // namespace
}  // namespace pkmfe::detail
