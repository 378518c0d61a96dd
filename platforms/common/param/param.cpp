// SPDX-License-Identifier: MIT
#include "param.hpp"

#include <atomic>

#include <time/hrt.hpp>
#include <uORB/Publication.hpp>
#include <uORB/topics/parameter_update.hpp>

namespace rfa
{

ParamStore &param_store()
{
	static ParamStore store{params::kParamTable};
	return store;
}

void publish_parameter_updates()
{
	static uORB::Publication<parameter_update_s> publication{topic::parameter_update};
	static uint32_t instance = 0;
	publication.advertise();

	param_store().set_change_listener([](uint32_t changed_count) {
		parameter_update_s update{};
		update.timestamp = hrt_absolute_time();
		update.instance = ++instance;
		update.changed_count = changed_count;
		update.custom_count = param_store().custom_count();
		publication.publish(update);
	});
}

}  // namespace rfa
