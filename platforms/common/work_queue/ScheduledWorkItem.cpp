// SPDX-License-Identifier: MIT
#include "ScheduledWorkItem.hpp"

#include "Scheduler.hpp"

namespace rfa
{

ScheduledWorkItem::~ScheduledWorkItem()
{
	ScheduleClear();
}

void ScheduledWorkItem::ScheduleOnInterval(uint32_t interval_us, uint32_t delay_us)
{
	_interval_us = interval_us;
	_scheduler.set_timer(*this, hrt_absolute_time() + delay_us, interval_us);
}

void ScheduledWorkItem::ScheduleDelayed(uint32_t delay_us)
{
	_interval_us = 0;
	_scheduler.set_timer(*this, hrt_absolute_time() + delay_us, 0);
}

void ScheduledWorkItem::ScheduleClear()
{
	_scheduler.clear_timer(*this);
}

}  // namespace rfa
