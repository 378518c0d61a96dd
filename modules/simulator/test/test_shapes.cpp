// SPDX-License-Identifier: MIT
// Each shape's ray and contact queries against hits worked out by hand: a ray from inside, a tangent
// ray, a parallel ray, a shape behind the origin and the range cut-off.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <world/Shapes.hpp>

namespace
{

using namespace rfa::sim;

constexpr double kTol_m = 1e-9;
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

/// Pre-filled so that a test sees whether a miss wrote the normal.
Eigen::Vector3d unwritten() { return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()); }

TEST(Shapes, GroundIsSeenFromAboveOnly)
{
	Eigen::Vector3d n = unwritten();
	EXPECT_NEAR(ray_ground({0, 0, 2}, Eigen::Vector3d(1, 0, -1).normalized(), n), 2 * std::sqrt(2.0), kTol_m);
	EXPECT_TRUE(n.isApprox(kZ));

	n = unwritten();
	EXPECT_EQ(ray_ground({0, 0, -1}, -kZ, n), kNoHit) << "from below the ground";
	EXPECT_EQ(ray_ground({0, 0, -1}, kZ, n), kNoHit) << "from below, looking up through it";
	EXPECT_EQ(ray_ground({0, 0, 0}, -kZ, n), kNoHit) << "starting on it";
	EXPECT_EQ(ray_ground({0, 0, 2}, kX, n), kNoHit) << "parallel";
	EXPECT_EQ(ray_ground({0, 0, 2}, kZ, n), kNoHit) << "behind";
	EXPECT_EQ(ray_ground({0, 0, 2}, -kZ, n, 2.0), kNoHit) << "the range is exclusive";
	EXPECT_TRUE(n.hasNaN()) << "a miss leaves the normal alone";
	EXPECT_NEAR(ray_ground({0, 0, 2}, -kZ, n, 2.0 + kTol_m), 2.0, kTol_m);
}

TEST(Shapes, BoxRaysHitTheSlabIntersection)
{
	const Box box{{5, 0, 1}, {2, 2, 2}};
	Eigen::Vector3d n = unwritten();
	EXPECT_NEAR(ray_box(box, {0, 0, 1}, kX, n), 4.0, kTol_m);
	EXPECT_TRUE(n.isApprox(-kX));
	EXPECT_NEAR(ray_box(box, {5, 0, 5}, -kZ, n), 3.0, kTol_m) << "onto the top";
	EXPECT_TRUE(n.isApprox(kZ));

	n = unwritten();
	EXPECT_EQ(ray_box(box, {5, 0, 1}, kX, n), kNoHit) << "from inside";
	EXPECT_EQ(ray_box(box, {5.5, 0.5, 1.5}, Eigen::Vector3d(1, -1, -1).normalized(), n), kNoHit) << "from inside";
	EXPECT_EQ(ray_box(box, {0, 1.5, 1}, kX, n), kNoHit) << "parallel to the side faces, beside the box";
	EXPECT_EQ(ray_box(box, {0, 1 + 1e-9, 1}, kX, n), kNoHit) << "just beside";
	EXPECT_EQ(ray_box(Box{{-5, 0, 1}, {2, 2, 2}}, {0, 0, 1}, kX, n), kNoHit) << "behind";
	EXPECT_EQ(ray_box(box, {0, 0, 1}, kX, n, 4.0), kNoHit) << "the range is exclusive";
	EXPECT_TRUE(n.hasNaN()) << "a miss leaves the normal alone";
	EXPECT_NEAR(ray_box(box, {0, 0, 1}, kX, n, 4.0 + kTol_m), 4.0, kTol_m);

	// Running along a face, and along an edge, counts as a hit on the face it enters.
	EXPECT_NEAR(ray_box(box, {0, 1, 1}, kX, n), 4.0, kTol_m);
	EXPECT_TRUE(n.isApprox(-kX));
	EXPECT_NEAR(ray_box(box, {0, 1, 2}, kX, n), 4.0, kTol_m);

	// Turned a quarter turn the 4 m side runs along y, so the near face is 1 m from the centre.
	EXPECT_NEAR(ray_box(Box{{5, 0, 1}, {4, 2, 2}, M_PI / 2}, {0, 0, 1}, kX, n), 4.0, kTol_m);
	EXPECT_NEAR((n - -kX).norm(), 0.0, 1e-12) << "the normal turns with the box";
	EXPECT_NEAR(ray_box(Box{{5, 0, 1}, {4, 2, 2}, M_PI / 2}, {0, 1.9, 1}, kX, n), 4.0, kTol_m);
}

TEST(Shapes, CylinderRaysHitTheSideOrTheCaps)
{
	const Cylinder trunk{{5, 0}, 0.5, 0, 3};
	Eigen::Vector3d n = unwritten();
	EXPECT_NEAR(ray_cylinder(trunk, {0, 0, 1}, kX, n), 4.5, kTol_m);
	EXPECT_TRUE(n.isApprox(-kX));

	n = unwritten();
	EXPECT_EQ(ray_cylinder(trunk, {5, 0, 1}, kX, n), kNoHit) << "from inside, through the side";
	EXPECT_EQ(ray_cylinder(trunk, {5, 0, 1}, kZ, n), kNoHit) << "from inside, through the top";
	EXPECT_EQ(ray_cylinder(trunk, {5, 0, 1}, -kZ, n), kNoHit) << "from inside, through the bottom";
	EXPECT_EQ(ray_cylinder(trunk, {0, 0.5 + 1e-6, 1}, kX, n), kNoHit) << "just beside";
	EXPECT_EQ(ray_cylinder(trunk, {5.6, 0, 5}, -kZ, n), kNoHit) << "parallel to the axis, beside it";
	EXPECT_EQ(ray_cylinder(trunk, {0, 0, 3 + 1e-9}, kX, n), kNoHit) << "level, just over the top";
	EXPECT_EQ(ray_cylinder(Cylinder{{-5, 0}, 0.5, 0, 3}, {0, 0, 1}, kX, n), kNoHit) << "behind";
	EXPECT_EQ(ray_cylinder(trunk, {0, 0, 1}, kX, n, 4.5), kNoHit) << "the range is exclusive";
	EXPECT_EQ(ray_cylinder(trunk, {5, 0, 5}, -kZ, n, 2.0), kNoHit) << "the range cuts caps too";
	EXPECT_TRUE(n.hasNaN()) << "a miss leaves the normal alone";
	EXPECT_NEAR(ray_cylinder(trunk, {0, 0, 1}, kX, n, 4.5 + kTol_m), 4.5, kTol_m);

	// Tangent: the double root of the quadratic, at the side of the trunk.
	EXPECT_NEAR(ray_cylinder(trunk, {0, 0.5, 1}, kX, n), 5.0, kTol_m);
	EXPECT_TRUE(n.isApprox(kY));

	// Parallel to the axis only the caps can be hit, each from outside.
	EXPECT_NEAR(ray_cylinder(trunk, {5, 0.3, 5}, -kZ, n), 2.0, kTol_m);
	EXPECT_TRUE(n.isApprox(kZ));
	EXPECT_NEAR(ray_cylinder(trunk, {5, 0, -1}, kZ, n), 1.0, kTol_m);
	EXPECT_TRUE(n.isApprox(-kZ));

	// Level with the top the side is still hit. Coming down at 45 deg, a ray crossing the top's plane
	// over the trunk enters by the cap; one crossing it short of the trunk enters by the side.
	EXPECT_NEAR(ray_cylinder(trunk, {0, 0, 3}, kX, n), 4.5, kTol_m);
	const Eigen::Vector3d down_x = Eigen::Vector3d(1, 0, -1).normalized();
	EXPECT_NEAR(ray_cylinder(trunk, {3.5, 0, 4.5}, down_x, n), 1.5 * std::sqrt(2.0), kTol_m);
	EXPECT_TRUE(n.isApprox(kZ));
	EXPECT_NEAR(ray_cylinder(trunk, {2.5, 0, 4.5}, down_x, n), 2.0 * std::sqrt(2.0), kTol_m);
	EXPECT_TRUE(n.isApprox(-kX));
}

TEST(Shapes, SphereRaysHitTheNearerRoot)
{
	const Sphere canopy{{5, 0, 1}, 1};
	Eigen::Vector3d n = unwritten();
	EXPECT_NEAR(ray_sphere(canopy, {0, 0, 1}, kX, n), 4.0, kTol_m);
	EXPECT_TRUE(n.isApprox(-kX));

	n = unwritten();
	EXPECT_EQ(ray_sphere(canopy, {5, 0, 1}, kX, n), kNoHit) << "from the centre";
	EXPECT_EQ(ray_sphere(canopy, {4.5, 0, 1}, kX, n), kNoHit) << "from inside, towards the far side";
	EXPECT_EQ(ray_sphere(canopy, {0, 1 + 1e-6, 1}, kX, n), kNoHit) << "just beside";
	EXPECT_EQ(ray_sphere(canopy, {0, 1.5, 1}, kX, n), kNoHit) << "parallel to the line to the centre, beside it";
	EXPECT_EQ(ray_sphere(Sphere{{-5, 0, 1}, 1}, {0, 0, 1}, kX, n), kNoHit) << "behind";
	EXPECT_EQ(ray_sphere(canopy, {0, 0, 1}, kX, n, 4.0), kNoHit) << "the range is exclusive";
	EXPECT_TRUE(n.hasNaN()) << "a miss leaves the normal alone";
	EXPECT_NEAR(ray_sphere(canopy, {0, 0, 1}, kX, n, 4.0 + kTol_m), 4.0, kTol_m);

	EXPECT_NEAR(ray_sphere(canopy, {0, 1, 1}, kX, n), 5.0, kTol_m) << "tangent";
	EXPECT_TRUE(n.isApprox(kY));
	// Oblique: offset 0.6 from the centre line enters at 5 - sqrt(1 - 0.36) along the ray.
	EXPECT_NEAR(ray_sphere(canopy, {0, 0, 1.6}, kX, n), 4.2, kTol_m);
	EXPECT_TRUE(n.isApprox(Eigen::Vector3d(-0.8, 0, 0.6)));
}

TEST(Shapes, MovingBoxIsHitWhereItIsAtTheRayTime)
{
	// At 1 m/s along x from 0 to 4 m: at 2 s the box is at x = 2, at 0 s at x = 0.
	const MovingBox person{{0.5, 0.5, 1.7}, 1.0, {{0, 0, 0.85}, {4, 0, 0.85}}};
	EXPECT_TRUE(person.box_at(2.0).centre_m.isApprox(Eigen::Vector3d(2, 0, 0.85)));
	EXPECT_EQ(person.box_at(2.0).reflectivity, person.reflectivity);

	Eigen::Vector3d n = unwritten();
	EXPECT_NEAR(ray_moving_box(person, 2.0, {2, -5, 1}, kY, n), 4.75, kTol_m);
	EXPECT_TRUE(n.isApprox(-kY));

	n = unwritten();
	EXPECT_EQ(ray_moving_box(person, 0.0, {2, -5, 1}, kY, n), kNoHit) << "not there yet";
	EXPECT_EQ(ray_moving_box(person, 2.0, {2, 0, 1}, -kX, n), kNoHit) << "from inside";
	EXPECT_EQ(ray_moving_box(person, 2.0, {2.25 + 1e-9, -5, 1}, kY, n), kNoHit) << "parallel, just beside";
	EXPECT_EQ(ray_moving_box(person, 2.0, {2, 5, 1}, kY, n), kNoHit) << "behind";
	EXPECT_EQ(ray_moving_box(person, 2.0, {2, -5, 1}, kY, n, 4.75), kNoHit) << "the range is exclusive";
	EXPECT_TRUE(n.hasNaN()) << "a miss leaves the normal alone";
	EXPECT_NEAR(ray_moving_box(person, 2.0, {2, -5, 1}, kY, n, 4.75 + kTol_m), 4.75, kTol_m);

	EXPECT_NEAR(ray_moving_box(person, 0.0, {2, 0, 1}, -kX, n), 1.75, kTol_m) << "the same origin, outside at 0 s";
	EXPECT_NEAR(ray_moving_box(person, 2.0, {2.25, -5, 1}, kY, n), 4.75, kTol_m) << "along the face";
}

TEST(Shapes, ContactIsAtTheSurfaceDistance)
{
	// Each ball is placed 0.5 m from the surface (a 0.3-0.4-0.5 triangle round edges and corners).
	const Box box{{5, 0, 1}, {2, 2, 2}};
	EXPECT_TRUE(touches_box(box, {6.5, 0, 1}, 0.5));
	EXPECT_FALSE(touches_box(box, {6.5, 0, 1}, 0.5 - kTol_m));
	EXPECT_TRUE(touches_box(box, {6.3, 1.4, 1}, 0.5 + kTol_m)) << "round the edge";
	EXPECT_FALSE(touches_box(box, {6.3, 1.4, 1}, 0.5 - kTol_m));
	EXPECT_TRUE(touches_box(box, {5, 0, 1}, 0.0)) << "inside";
	const Box turned{{5, 0, 1}, {2, 2, 2}, M_PI / 4};
	EXPECT_TRUE(touches_box(turned, {5 + std::sqrt(2.0) + 0.5, 0, 1}, 0.5 + kTol_m)) << "at the turned corner";
	EXPECT_FALSE(touches_box(turned, {5 + std::sqrt(2.0) + 0.5, 0, 1}, 0.5 - kTol_m));

	const Cylinder trunk{{5, 0}, 0.5, 0, 3};
	EXPECT_TRUE(touches_cylinder(trunk, {6, 0, 1}, 0.5 + kTol_m));
	EXPECT_FALSE(touches_cylinder(trunk, {6, 0, 1}, 0.5 - kTol_m));
	EXPECT_TRUE(touches_cylinder(trunk, {5, 0, 3.5}, 0.5 + kTol_m)) << "over the top";
	EXPECT_FALSE(touches_cylinder(trunk, {5, 0, 3.5}, 0.5 - kTol_m));
	EXPECT_TRUE(touches_cylinder(trunk, {5.8, 0, 3.4}, 0.5 + kTol_m)) << "round the top edge";
	EXPECT_FALSE(touches_cylinder(trunk, {5.8, 0, 3.4}, 0.5 - kTol_m));
	EXPECT_TRUE(touches_cylinder(trunk, {5, 0, 1}, 0.0)) << "inside";

	const Sphere canopy{{5, 0, 1}, 1};
	EXPECT_TRUE(touches_sphere(canopy, {5, 0.9, 2.2}, 0.5 + kTol_m));
	EXPECT_FALSE(touches_sphere(canopy, {5, 0.9, 2.2}, 0.5 - kTol_m));
	EXPECT_TRUE(touches_sphere(canopy, {5, 0, 1}, 0.0)) << "inside";

	const MovingBox person{{0.5, 0.5, 1.7}, 1.0, {{0, 0, 0.85}, {4, 0, 0.85}}};
	EXPECT_TRUE(touches_moving_box(person, 2.0, {2.75, 0, 1}, 0.5 + kTol_m));
	EXPECT_FALSE(touches_moving_box(person, 2.0, {2.75, 0, 1}, 0.5 - kTol_m));
	EXPECT_FALSE(touches_moving_box(person, 0.0, {2.75, 0, 1}, 0.5 + kTol_m)) << "not there yet";
}

}  // namespace
