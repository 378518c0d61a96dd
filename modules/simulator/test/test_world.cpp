// SPDX-License-Identifier: MIT
// Worlds: analytic ray hits, grid traversal equal to brute force, world files, forest generation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include <plant/Random.hpp>
#include <world/WorldFile.hpp>

namespace
{

using namespace rfa::sim;

TEST(World, RaysHitPrimitivesWhereTheAnalyticAnswerIs)
{
	Eigen::Vector3d n;
	const Eigen::Vector3d origin(0, 0, 1);
	const Eigen::Vector3d x = Eigen::Vector3d::UnitX();

	EXPECT_NEAR(ray_box(Box{{5, 0, 1}, {2, 2, 2}}, origin, x, n), 4.0, 1e-6);
	EXPECT_TRUE(n.isApprox(-x));
	// Turned 45 deg: the edge points at the origin.
	EXPECT_NEAR(ray_box(Box{{5, 0, 1}, {2, 2, 2}, M_PI / 4}, origin, x, n), 5.0 - std::sqrt(2.0), 1e-6);
	EXPECT_EQ(ray_box(Box{{5, 3, 1}, {2, 2, 2}}, origin, x, n), World::kNoHit);
	EXPECT_EQ(ray_box(Box{{-5, 0, 1}, {2, 2, 2}}, origin, x, n), World::kNoHit) << "behind";

	EXPECT_NEAR(ray_cylinder(Cylinder{{5, 0}, 0.5, 0, 3}, origin, x, n), 4.5, 1e-6);
	// Oblique: offset 0.3 from the axis hits at x = 5 - sqrt(0.25 - 0.09).
	EXPECT_NEAR(ray_cylinder(Cylinder{{5, 0.3}, 0.5, 0, 3}, origin, x, n), 5.0 - std::sqrt(0.16), 1e-6);
	EXPECT_EQ(ray_cylinder(Cylinder{{5, 0}, 0.5, 2, 3}, origin, x, n), World::kNoHit) << "passes under";
	const Eigen::Vector3d down = Eigen::Vector3d(0, 0, -1);
	EXPECT_NEAR(ray_cylinder(Cylinder{{0, 0}, 0.5, 0, 0.4}, origin, down, n), 0.6, 1e-6) << "top cap";

	EXPECT_NEAR(ray_sphere(Sphere{{0, 0, 10}, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), n), 8.0, 1e-6);
	const Eigen::Vector3d d = Eigen::Vector3d(1, 1, 0).normalized();
	EXPECT_NEAR(ray_sphere(Sphere{{4, 4, 0}, 1}, Eigen::Vector3d::Zero(), d, n), std::sqrt(32.0) - 1.0, 1e-6);

	World ground;
	ground.build();
	RayHit hit{};
	ASSERT_TRUE(ground.raycast({0, 0, 2}, Eigen::Vector3d(1, 0, -1).normalized(), 40, 0, hit));
	EXPECT_NEAR(hit.distance_m, 2 * std::sqrt(2.0), 1e-6);
	EXPECT_FALSE(ground.raycast({0, 0, 2}, Eigen::Vector3d(1, 0, 1).normalized(), 40, 0, hit)) << "sky";
}

TEST(World, GridGivesTheSameHitsAsTestingEverything)
{
	World built;
	generate_forest(built, {2, -10}, {32, 10}, 0.3, 42);
	built.add(Box{{10, 0, 1}, {1, 3, 2}, 0.3});
	World brute = built;  // not built: tests every obstacle
	built.build();
	Random random(3);
	int hits = 0;

	for (int i = 0; i < 20000; i++) {
		const Eigen::Vector3d origin(random.uniform(-5, 35), random.uniform(-12, 12), random.uniform(0.2, 3));
		const Eigen::Vector3d direction = Eigen::Vector3d(random.normal(), random.normal(), random.normal()).normalized();
		RayHit a{}, b{};
		const bool ha = built.raycast(origin, direction, 40, 0, a);
		const bool hb = brute.raycast(origin, direction, 40, 0, b);
		ASSERT_EQ(ha, hb) << i;

		if (ha) {
			ASSERT_NEAR(a.distance_m, b.distance_m, 1e-9) << i;
			hits++;
		}
	}

	EXPECT_GT(hits, 10000);
}

TEST(World, ForestIsDeterministicWithNarrowPassages)
{
	World a, b, c;
	generate_forest(a, {2, -10}, {32, 10}, 0.3, 42, 0.6);
	generate_forest(b, {2, -10}, {32, 10}, 0.3, 42, 0.6);
	generate_forest(c, {2, -10}, {32, 10}, 0.3, 43, 0.6);
	ASSERT_EQ(a.cylinders().size(), b.cylinders().size());
	EXPECT_EQ(a.cylinders()[7].centre_m, b.cylinders()[7].centre_m);
	EXPECT_NE(a.cylinders()[7].centre_m, c.cylinders()[7].centre_m);
	EXPECT_GT(a.cylinders().size(), 150u);

	int narrow = 0;
	double smallest = 1e9;
	const auto &trees = a.cylinders();

	for (size_t i = 0; i < trees.size(); i++) {
		for (size_t j = i + 1; j < trees.size(); j++) {
			const double gap = (trees[i].centre_m - trees[j].centre_m).norm() - trees[i].radius_m - trees[j].radius_m;
			smallest = std::min(smallest, gap);
			narrow += gap < 1.0 ? 1 : 0;
		}

		EXPECT_GE(trees[i].centre_m.x(), 2.0);
		EXPECT_LE(trees[i].centre_m.x(), 32.0);
	}

	EXPECT_GT(narrow, 10) << "passages narrower than 1 m";
	EXPECT_GE(smallest, 0.6);

	for (const Sphere &canopy : a.spheres()) {
		EXPECT_GT(canopy.centre_m.z() - canopy.radius_m, 2.5) << "canopies stay above flight level";
	}
}

TEST(World, FilesLoadAndErrorsNameTheLine)
{
	World world;
	WorldLoad load = load_world_text("# room\nground on\nwall 0 0 4 0 3\nbox 1 1 0.5 1 1 1 30 200\n"
					 "cylinder 3 3 0.2 0 2\nsphere 0 0 5 1\nmoving_box 0.5 0.5 1.7 1 0 0 1 4 0 1\n",
					 "test.world", world);
	ASSERT_TRUE(load.ok) << load.error;
	EXPECT_EQ(world.obstacle_count(), 5u);
	EXPECT_NEAR(world.boxes()[0].size_m.x(), 4.0, 1e-12) << "wall length";

	const std::pair<const char *, const char *> bad[] = {
		{"ground on\nbox 1 2 3\n", "test.world:2: box"},
		{"box 1 1 1 -1 1 1\n", "test.world:1:"},
		{"tree 1 2\n", "test.world:1: unknown directive 'tree'"},
		{"sphere 0 0 0 abc\n", "test.world:1: 'sphere' takes numbers"},
		{"ground maybe\n", "test.world:1: ground"},
		{"\n\nmoving_box 1 1 1 1 0 0 0\n", "test.world:3: moving_box"},
		{"wall 0 0 0 0 3\n", "test.world:1: a wall needs"},
		{"forest 0 0 10 10 5 1\n", "test.world:1: forest"},
		// Past the world's limits: the grid would need more cells than an int counts, or gigabytes.
		{"cylinder 0 0 1e99 1.2 1.5\n", "test.world:1: cylinder"},
		{"box 0 0 0 1 1 1\nsphere 1e9 0 0 1\n", "test.world:2: sphere"},
		{"wall -600 0 400 0 3\n", "test.world:1: wall"},
		{"moving_box 1 1 1 1 0 0 0 1e7 0 0\n", "test.world:1: moving_box"},
		{"forest -100 -100 100 100 1 1\n", "test.world:1: forest"},
		{"forest 0 0 10 10 0.3 1e300\n", "test.world:1: forest"},
		{"forest 0 0 30 25 2 1\nforest 40 0 70 25 2 1\n", "test.world:2: forests of more than 2000 trees"},
	};

	for (const auto &[text, message] : bad) {
		World w;
		w.add(Sphere{{0, 0, 0}, 1});
		const WorldLoad result = load_world_text(text, "test.world", w);
		EXPECT_FALSE(result.ok) << text;
		EXPECT_NE(result.error.find(message), std::string::npos) << result.error;
		EXPECT_EQ(w.obstacle_count(), 0u) << "a failed load leaves nothing";
	}

	EXPECT_FALSE(load_world_file("/nonexistent.world", world).ok);
}

TEST(World, FilesMustBeRegular)
{
	// WORLD=/dev/zero once read without end at boot, and a FIFO blocked it.
	const std::string fifo = ::testing::TempDir() + "rfa_world_fifo_" + std::to_string(getpid());
	ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);

	for (const std::string &path : {std::string("/dev/zero"), fifo}) {
		World world;
		const WorldLoad result = load_world_file(path, world);
		EXPECT_FALSE(result.ok) << path;
		EXPECT_NE(result.error.find(path + ": not a regular file"), std::string::npos) << result.error;
	}

	unlink(fifo.c_str());
}

TEST(World, MovingBoxLoopsAndContactIsDetected)
{
	MovingBox person{{0.5, 0.5, 1.7}, 1.0, {{0, 0, 0.85}, {4, 0, 0.85}}};
	EXPECT_TRUE(person.centre_at(2.0).isApprox(Eigen::Vector3d(2, 0, 0.85)));
	EXPECT_TRUE(person.centre_at(6.0).isApprox(Eigen::Vector3d(2, 0, 0.85))) << "on the way back";
	World world;
	world.add(person);
	world.add(Cylinder{{10, 0}, 0.2, 0, 5});
	world.build();
	EXPECT_TRUE(world.touches_obstacle({2.3, 0, 1}, 0.1, 2.0));
	EXPECT_FALSE(world.touches_obstacle({2.3, 0, 1}, 0.1, 0.0));
	EXPECT_TRUE(world.touches_obstacle({10.25, 0, 1}, 0.1, 0.0));
	EXPECT_FALSE(world.touches_obstacle({10.35, 0, 1}, 0.1, 0.0));
}

TEST(World, RaycastReturnsTheNearestShapeWithItsReflectivity)
{
	// Along +x at 1 m: a trunk at 3 m, a box at 6 m, a canopy at 9 m; a person crossing at 2 m at 2 s.
	World world;
	world.add(Cylinder{{3.5, 0}, 0.5, 0, 3, 91});
	world.add(Box{{7, 0, 1}, {2, 2, 2}, 0.0, 121});
	world.add(Sphere{{10, 0, 1}, 1, 61});
	world.add(MovingBox{{0.5, 0.5, 1.7}, 1.0, {{2.25, -2, 0.85}, {2.25, 2, 0.85}}, 151});
	World built = world;
	built.build();
	const Eigen::Vector3d origin(0, 0, 1);
	const Eigen::Vector3d x = Eigen::Vector3d::UnitX();

	for (const World *w : {&world, &built}) {
		RayHit hit{};
		ASSERT_TRUE(w->raycast(origin, x, 40, 0.0, hit));
		EXPECT_NEAR(hit.distance_m, 3.0, 1e-9);
		EXPECT_EQ(hit.reflectivity, 91);
		ASSERT_TRUE(w->raycast(origin, x, 40, 2.0, hit));
		EXPECT_NEAR(hit.distance_m, 2.0, 1e-9) << "the person, crossing";
		EXPECT_EQ(hit.reflectivity, 151);
		EXPECT_TRUE(hit.normal.isApprox(-x));
		ASSERT_TRUE(w->raycast({5, 0, 1}, x, 40, 0.0, hit));
		EXPECT_NEAR(hit.distance_m, 1.0, 1e-9);
		EXPECT_EQ(hit.reflectivity, 121);
		ASSERT_TRUE(w->raycast({7.5, 0, 1}, x, 40, 0.0, hit));
		EXPECT_NEAR(hit.distance_m, 1.5, 1e-9) << "out of the box, which is not seen from inside";
		EXPECT_EQ(hit.reflectivity, 61);
		EXPECT_FALSE(w->raycast(origin, x, 3.0, 0.0, hit)) << "the range is exclusive";
		ASSERT_TRUE(w->raycast({0, 0, 4}, Eigen::Vector3d(0, 0.6, -0.8), 40, 0.0, hit));
		EXPECT_NEAR(hit.distance_m, 5.0, 1e-9) << "the ground, at the default reflectivity";
		EXPECT_EQ(hit.reflectivity, 30);
	}
}

}  // namespace

TEST(World, ClearanceIsTheGapOfASphereToTheNearestObstacle)
{
	World world;
	world.set_ground(true);
	world.add(Box{{2.0, 0.0, 1.0}, {1.0, 1.0, 2.0}});  // faces at x = 1.5 and 2.5
	world.build();
	// A 0.15 m sphere 1 m before the face: a gap of 0.85 m, found to within 5 mm.
	EXPECT_NEAR(world.clearance({0.5, 0.0, 1.0}, 0.15, 2.0, 0.0), 0.85, 0.005);
	EXPECT_EQ(world.clearance({1.4, 0.0, 1.0}, 0.15, 2.0, 0.0), 0.0) << "touching";
	EXPECT_TRUE(std::isinf(world.clearance({-5.0, 0.0, 1.0}, 0.15, 2.0, 0.0))) << "nothing within 2 m; the ground is no obstacle";
}
