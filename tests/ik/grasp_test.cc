// Properties every grasp primitive must have (SPEC §4): contact on the
// surface, orthonormal hand axes, the wrist rule, left/right mirror symmetry,
// invariance under moving the whole scene, and Validate() refusals.
#include "objik/ik/grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "ik/grasp_test_util.h"

namespace objik::ik {
namespace {

using grasp_test::AxisAngle;
using grasp_test::MakeJob;

constexpr double kSurfaceTol = 1e-9;  // issue 3: contact on the surface
constexpr double kAxisTol = 1e-12;

// Distance of the grasp's touch point from the primitive's surface [m].
double SurfaceDistance(const GraspJob& job, const GraspResult& r) {
  const Quat R_WP = job.R_WO * job.primitive.R_OP;
  const Vec3 p_WP = job.p_WO + job.R_WO * job.primitive.p_OP;
  const Vec3 c = glm::conjugate(R_WP) * (r.p_WC - p_WP);
  const auto& s = job.primitive.size;
  switch (job.primitive.type) {
    case PrimitiveType::kCylinder:
      return std::abs(std::hypot(c.x, c.y) - s[0]) +
             std::max(0.0, std::abs(c.z) - s[1]);
    case PrimitiveType::kSphere:
      return std::abs(glm::length(c) - s[0]);
    case PrimitiveType::kBox: {
      double outside = 0, deepest = -1e9;
      for (int i = 0; i < 3; ++i) {
        outside = std::max(outside, std::abs(c[i]) - s[i]);
        deepest = std::max(deepest, std::abs(c[i]) - s[i]);
      }
      return std::max(outside, -deepest);
    }
    case PrimitiveType::kEdge:
      return std::hypot(c.y, c.z) + std::max(0.0, std::abs(c.x) - s[0]);
    case PrimitiveType::kButton:
      return glm::length(r.p_WI - p_WP);
  }
  return 1;
}

// Random reachable scenes of every primitive type, both arms.
std::vector<GraspJob> RandomJobs(int count) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<GraspJob> jobs;
  for (int i = 0; static_cast<int>(jobs.size()) < count; ++i) {
    const auto type = static_cast<PrimitiveType>(i % 5);
    const Vec3 p(0.35 + 0.15 * u(rng), 0.3 * u(rng), 1.1 + 0.3 * u(rng));
    const Quat R = AxisAngle(180 * u(rng), Vec3(u(rng), u(rng), u(rng)));
    std::array<double, 3> size{0.02 + 0.03 * (u(rng) + 1),
                               0.05 + 0.05 * (u(rng) + 1),
                               0.03 + 0.1 * (u(rng) + 1)};
    if (i % 10 == 7) size = {0.2, 0.35, 0.25};  // large (flat) boxes
    GraspJob job = MakeJob(type, p, R, size, i % 2 ? Arm::kLeft : Arm::kRight);
    job.direction = (i / 5) % 3 - 1;
    job.variant = (i / 5) % GraspVariantCount(job);  // every alternative grip
    if (job.Validate()) jobs.push_back(job);  // e.g. no shoulder inside
  }
  return jobs;
}

void ExpectOrthonormalFrame(const GraspJob& job, const GraspResult& r) {
  EXPECT_NEAR(glm::length(r.hand_long_W), 1, kAxisTol);
  EXPECT_NEAR(glm::length(r.hand_back_W), 1, kAxisTol);
  EXPECT_NEAR(glm::dot(r.hand_long_W, r.hand_back_W), 0, kAxisTol);
  const Vec3 thumb = HandThumbAxis(job.arm, r.hand_long_W, r.hand_back_W);
  EXPECT_NEAR(glm::length(thumb - r.hand_thumb_W), 0, 1e-9);
}

void ExpectNear(const Vec3& a, const Vec3& b, double tol, const char* what) {
  EXPECT_LE(glm::length(a - b), tol) << what;
}

TEST(GraspJob, PutsEveryContactOnThePrimitiveSurface) {
  for (const GraspJob& job : RandomJobs(500)) {
    const GraspResult r = job.Run();
    ASSERT_EQ(r.status, IkStatus::kOk);
    EXPECT_LE(SurfaceDistance(job, r), kSurfaceTol)
        << PrimitiveTypeName(job.primitive.type);
  }
}

TEST(GraspJob, ReturnsUnitOrthogonalHandAxesWithTheArmsThumbSide) {
  for (const GraspJob& job : RandomJobs(500)) {
    ExpectOrthonormalFrame(job, job.Run());
  }
}

TEST(GraspJob, PlacesTheWristBackAlongTheLongAxisAndOutOfTheBackOfTheHand) {
  for (const GraspJob& job : RandomJobs(100)) {
    const GraspResult r = job.Run();
    const Vec3 expected = r.p_WC - 0.75 * job.hand_len * r.hand_long_W +
                          0.5 * job.hand_thickness * r.hand_back_W;
    ExpectNear(r.p_WT, expected, 1e-12, PrimitiveTypeName(job.primitive.type));
  }
}

TEST(GraspJob, IsMirrorSymmetricBetweenTheLeftAndRightArm) {
  for (const GraspJob& job : RandomJobs(500)) {
    const GraspJob mirrored = grasp_test::MirrorJob(job);
    const GraspResult a = job.Run(), b = mirrored.Run();
    ASSERT_EQ(b.status, IkStatus::kOk);
    const char* name = PrimitiveTypeName(job.primitive.type);
    ExpectNear(b.p_WC, grasp_test::MirrorPoint(job, a.p_WC), 1e-9, name);
    ExpectNear(b.p_WT, grasp_test::MirrorPoint(job, a.p_WT), 1e-9, name);
    ExpectNear(b.hand_long_W, grasp_test::MirrorDir(job.axes, a.hand_long_W),
               1e-9, name);
    ExpectNear(b.hand_back_W, grasp_test::MirrorDir(job.axes, a.hand_back_W),
               1e-9, name);
    EXPECT_EQ(a.pose, b.pose);
    EXPECT_EQ(a.two_hands, b.two_hands);
  }
}

TEST(GraspJob, MovesAlongWithARigidMotionOfTheWholeScene) {
  const Quat Q = AxisAngle(73, Vec3(0.3, -1, 0.5));  // e.g. a y-up, turned rig
  const Vec3 t(2, -5, 0.7);
  for (const GraspJob& job : RandomJobs(300)) {
    const GraspResult a = job.Run();
    const GraspResult b = grasp_test::MoveJob(job, Q, t).Run();
    ASSERT_EQ(b.status, IkStatus::kOk);
    const char* name = PrimitiveTypeName(job.primitive.type);
    ExpectNear(b.p_WC, Q * a.p_WC + t, 1e-9, name);
    ExpectNear(b.p_WT, Q * a.p_WT + t, 1e-9, name);
    ExpectNear(b.hand_long_W, Q * a.hand_long_W, 1e-9, name);
    ExpectNear(b.hand_back_W, Q * a.hand_back_W, 1e-9, name);
  }
}

TEST(GraspJob, GivesTheSameGraspWhateverSplitOfObjectAndPrimitiveFrames) {
  for (GraspJob job : RandomJobs(100)) {
    const GraspResult a = job.Run();
    // same world primitive frame, expressed through an offset site
    const Quat R_OP = AxisAngle(40, Vec3(1, 2, 3));
    const Vec3 p_OP(0.05, -0.02, 0.1);
    const Quat R_WP = job.R_WO;
    job.R_WO = glm::normalize(R_WP * glm::conjugate(R_OP));
    job.p_WO = job.p_WO - job.R_WO * p_OP;
    job.primitive.R_OP = R_OP;
    job.primitive.p_OP = p_OP;
    const GraspResult b = job.Run();
    ExpectNear(a.p_WT, b.p_WT, 1e-9, PrimitiveTypeName(job.primitive.type));
    ExpectNear(a.hand_long_W, b.hand_long_W, 1e-9, "long");
  }
}

TEST(GraspJob, ValidateRefusesDegenerateInputs) {
  const Quat id(1, 0, 0, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const GraspJob good =
      MakeJob(PrimitiveType::kSphere, {0.4, -0.2, 1.2}, id, {0.04, 0, 0});
  ASSERT_TRUE(good.Validate());
  const auto refused = [](GraspJob job, const char* what) {
    EXPECT_FALSE(job.Validate()) << what;
    EXPECT_EQ(job.Run().status, IkStatus::kInvalidInput) << what;
  };
  GraspJob j = good;
  j.p_WO = j.p_WS;  // primitive at the shoulder
  refused(j, "primitive at the shoulder");
  j = good;
  j.p_WO = j.p_WS + Vec3(0.02, 0, 0);  // shoulder inside the 4 cm ball
  refused(j, "shoulder inside the sphere");
  j = MakeJob(PrimitiveType::kBox, grasp_test::kRightShoulder + Vec3(0.1, 0, 0),
              id, {0.2, 0.2, 0.2});
  refused(j, "shoulder inside the box");
  j = MakeJob(PrimitiveType::kCylinder,
              grasp_test::kRightShoulder + Vec3(0, 0, 0.1), id, {0.03, 0.3, 0});
  refused(j, "shoulder inside the cylinder");
  j = good;
  j.primitive.size[0] = 0;
  refused(j, "zero radius");
  j = MakeJob(PrimitiveType::kBox, {0.4, -0.2, 1.2}, id, {0.1, 0, 0.1});
  refused(j, "zero box extent");
  j = MakeJob(PrimitiveType::kEdge, {0.4, -0.2, 1.2}, id, {0, 0, 0});
  refused(j, "zero-length edge");
  j = good;
  j.variant = 1;  // a sphere has one grip only
  refused(j, "variant out of range");
  j = good;
  j.variant = -1;
  refused(j, "negative variant");
  j = good;
  j.p_WO.x = nan;
  refused(j, "NaN position");
  j = good;
  j.primitive.size[0] = nan;
  refused(j, "NaN size");
  j = good;
  j.R_WO = Quat(1, 0.1, 0, 0);
  refused(j, "non-unit object rotation");
  j = good;
  j.axes.up = {0, 0, 2};
  refused(j, "non-unit body axis");
  j = good;
  j.axes.up = glm::normalize(Vec3(0, 0.1, 1));
  refused(j, "non-orthogonal body axes");
  j = good;
  j.hand_len = 0;
  refused(j, "zero hand length");
  j = good;
  j.arm = Arm::kBoth;
  refused(j, "both arms");
  j = MakeJob(PrimitiveType::kButton, {0.4, -0.2, 1.2}, id, {0, 0, 0});
  ASSERT_TRUE(j.Validate());
  j.index.len_m[1] = 0;
  refused(j, "zero index phalanx");
}

}  // namespace
}  // namespace objik::ik
