// SPDX-License-Identifier: MIT
#pragma once

#include "WorkItem.hpp"

namespace rfa
{

/// A work item that also runs on a timer: periodically or once after a delay.
class ScheduledWorkItem : public WorkItem
{
public:
	using WorkItem::WorkItem;
	~ScheduledWorkItem() override;

	/// Runs every `interval_us`, the first time `delay_us` from now.
	void ScheduleOnInterval(uint32_t interval_us, uint32_t delay_us = 0);

	/// Runs once, `delay_us` from now (replaces an interval).
	void ScheduleDelayed(uint32_t delay_us);

	/// Cancels the timer; a run already queued still happens.
	void ScheduleClear();

	uint32_t interval_us() const { return _interval_us; }

private:
	uint32_t _interval_us{0};
};

}  // namespace rfa
