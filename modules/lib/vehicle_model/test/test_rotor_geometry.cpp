// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <vehicle_model/RotorGeometry.hpp>

namespace
{

TEST(RotorGeometry, EffectivenessMatrixMatchesThePaper)
{
	rfa::RotorGeometry geometry;
	const double a = 0.063 * std::sqrt(2.0) / 2.0;
	const double k = 0.0107;
	Eigen::Matrix4d expected;
	// Written out from the paper's Eq. (4).
	expected << 1, 1, 1, 1,
		 -a, a, a, -a,
		 -a, a, -a, a,
		 -k, -k, k, k;
	EXPECT_TRUE(rfa::effectiveness_matrix(geometry).isApprox(expected, 1e-12)) << rfa::effectiveness_matrix(geometry);
}

TEST(RotorGeometry, OppositeRotorsMirror)
{
	rfa::RotorGeometry geometry;

	for (int i = 0; i < 4; i++) {
		const int j = rfa::RotorGeometry::kOpposite[i];
		EXPECT_TRUE((geometry.position(i) + geometry.position(j)).isZero(1e-15));
		EXPECT_EQ(rfa::RotorGeometry::kYawSign[i], rfa::RotorGeometry::kYawSign[j]);
	}
}

}  // namespace
