// SPDX-License-Identifier: MIT
#pragma once

#include <concepts>
#include <memory>
#include <type_traits>

#include <Eigen/Core>

namespace rfa::planner
{

/// What the searches ask the map: a non-owning reference to any callable
/// `bool(const Eigen::Vector3d &point_m)` that says whether a point is blocked, e.g.
/// `[&](const Eigen::Vector3d &p) { return grid.occupied_inflated(p); }` or an OctoMap lookup
/// with its own policy for unknown space. One indirect call per query and no allocation, unlike
/// std::function. The callable must outlive the search: a lambda written in the call is fine.
class BlockedQuery
{
public:
	template <class F>
		requires(!std::same_as<std::remove_cvref_t<F>, BlockedQuery> && std::is_invocable_r_v<bool, const F &, const Eigen::Vector3d &>)
	BlockedQuery(const F &f) : _callable(static_cast<const void *>(std::addressof(f))), _call(&call<F>)
	{
	}

	bool operator()(const Eigen::Vector3d &point_m) const { return _call(_callable, point_m); }

private:
	template <class F> static bool call(const void *callable, const Eigen::Vector3d &point_m)
	{
		return (*static_cast<const F *>(callable))(point_m);
	}

	const void *_callable;
	bool (*_call)(const void *, const Eigen::Vector3d &);
};

}  // namespace rfa::planner
