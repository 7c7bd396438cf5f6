// Every reference pair (computed with GEOS polygons) must match to 1e-9; the kernels must be
// symmetric and invariant under a rigid motion applied to both boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/geometry/overlap.hpp"
#include "core/io/text_file.hpp"
#include "support/paths.hpp"

namespace motbench {
namespace {

struct RefPair {
  std::string kind;
  Box a, b;
  nlohmann::json expected;
};

Box box_of(const nlohmann::json& j) {
  return Box{j[0], j[1], j[2], j[3], j[4], j[5], j[6]};
}

std::vector<RefPair> load_pairs() {
  const std::string path = test::reference_dir() + "/geometry/box_pairs.json";
  const auto doc = nlohmann::json::parse(read_text_file(path));
  std::vector<RefPair> out;
  for (const auto& p : doc.at("pairs"))
    out.push_back({p.at("kind"), box_of(p.at("a")), box_of(p.at("b")), p});
  return out;
}

struct Kernel {
  const char* field;
  double (*fn)(const Box&, const Box&);
};
const Kernel kKernels[] = {
    {"bev_intersection", [](const Box& a, const Box& b) { return bev_intersection_area(a, b); }},
    {"bev_iou", [](const Box& a, const Box& b) { return bev_iou(a, b); }},
    {"bev_giou", [](const Box& a, const Box& b) { return bev_giou(a, b); }},
    {"iou_3d", [](const Box& a, const Box& b) { return iou_3d(a, b); }},
    {"giou_3d", [](const Box& a, const Box& b) { return giou_3d(a, b); }},
    {"center_dist_bev", [](const Box& a, const Box& b) { return center_distance_bev(a, b); }},
    {"center_dist_3d", [](const Box& a, const Box& b) { return center_distance_3d(a, b); }},
};

TEST(Overlap, MatchesGeosReferenceOnEveryPair) {
  MOTBENCH_REQUIRE_DIR(test::reference_dir() + "/geometry");
  const auto pairs = load_pairs();
  ASSERT_EQ(pairs.size(), 1511u);
  for (const auto& p : pairs) {
    for (const auto& k : kKernels) {
      const double want = p.expected.at(k.field).get<double>();
      EXPECT_NEAR(k.fn(p.a, p.b), want, 1e-9) << p.kind << " " << k.field;
    }
  }
}

TEST(Overlap, IsSymmetric) {
  MOTBENCH_REQUIRE_DIR(test::reference_dir() + "/geometry");
  for (const auto& p : load_pairs())
    for (const auto& k : kKernels)
      EXPECT_NEAR(k.fn(p.a, p.b), k.fn(p.b, p.a), 1e-12) << p.kind << " " << k.field;
}

Box moved(const Box& b, double angle, double tx, double ty, double tz) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Box{c * b.x - s * b.y + tx,   s * b.x + c * b.y + ty, b.z + tz, b.l, b.w, b.h,
             wrap_angle(b.yaw + angle)};
}

TEST(Overlap, IsInvariantUnderCommonRigidMotion) {
  MOTBENCH_REQUIRE_DIR(test::reference_dir() + "/geometry");
  const double motions[][4] = {
      {0.7, 12.5, -3.0, 1.0}, {-2.9, -40.0, 25.0, -0.5}, {3.1, 0.0, 0.0, 7.0}};
  for (const auto& p : load_pairs()) {
    for (const auto& m : motions) {
      const Box a = moved(p.a, m[0], m[1], m[2], m[3]);
      const Box b = moved(p.b, m[0], m[1], m[2], m[3]);
      for (const auto& k : kKernels)
        EXPECT_NEAR(k.fn(a, b), k.fn(p.a, p.b), 1e-9) << p.kind << " " << k.field;
    }
  }
}

TEST(Overlap, HandComputedCases) {
  const Box a{0, 0, 0, 4, 2, 2, 0};
  // Shifted by half its length: intersection 2 x 2 = 4, union 12.
  const Box b{2, 0, 0, 4, 2, 2, 0};
  EXPECT_NEAR(bev_intersection_area(a, b), 4.0, 1e-12);
  EXPECT_NEAR(bev_iou(a, b), 4.0 / 12.0, 1e-12);
  // Hull 6 x 2 = 12 = union, so GIoU = IoU.
  EXPECT_NEAR(bev_giou(a, b), 4.0 / 12.0, 1e-12);
  // Stacked: half the height overlaps -> 3D intersection 4 * 2 * 1 = 8 of 8 + 8 - ... (same l w).
  const Box c{0, 0, 1, 4, 2, 2, 0};
  EXPECT_NEAR(iou_3d(a, c), 8.0 / 24.0, 1e-12);
  // Far apart: GIoU approaches -1, IoU is 0.
  const Box far{100, 0, 0, 4, 2, 2, 0};
  EXPECT_EQ(bev_iou(a, far), 0.0);
  EXPECT_LT(giou_3d(a, far), -0.9);
  EXPECT_NEAR(center_distance_bev(a, far), 100.0, 1e-12);
}

}  // namespace
}  // namespace motbench
