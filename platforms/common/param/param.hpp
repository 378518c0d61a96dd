// SPDX-License-Identifier: MIT
#pragma once

// The parameters of this build: typed access for modules.
//
//   const float mass_kg = rfa::param_get<params::ParamId::VEH_MASS>();
//
// The return type follows the YAML declaration (float or int32_t), checked at compile time.

#include <param/ParamStore.hpp>
#include <param/parameters.hpp>

namespace rfa
{

/// The process-wide store over params::kParamTable.
ParamStore &param_store();

template<params::ParamId Id>
auto param_get()
{
	constexpr size_t index = static_cast<size_t>(Id);

	if constexpr (params::info(Id).type == ParamType::int32) {
		return param_store().get_int(index);

	} else {
		return param_store().get_float(index);
	}
}

/// Publishes parameter_update after every change of param_store(). Called once at boot.
void publish_parameter_updates();

}  // namespace rfa
