// SPDX-License-Identifier: MIT
#include "Expectation.hpp"

#include <cstdio>

namespace rfa::scenario
{

std::string unmet_expectations(std::span<const Expectation> expectations, const ScenarioMetrics &metrics)
{
	std::string unmet;

	for (const Expectation &e : expectations) {
		const double value = e.metric->value(metrics);

		if (!holds(value, e.comparison, e.value)) {
			const std::string name(e.metric->name);
			const char *format = "%s%s %s %g (is %.4g)";
			const char *separator = unmet.empty() ? "" : "; ";
			const int length = std::snprintf(nullptr, 0, format, separator, name.c_str(), to_string(e.comparison), e.value, value);
			std::string text(static_cast<size_t>(length) + 1, '\0');
			std::snprintf(text.data(), text.size(), format, separator, name.c_str(), to_string(e.comparison), e.value, value);
			text.resize(static_cast<size_t>(length));
			unmet += text;
		}
	}

	return unmet;
}

}  // namespace rfa::scenario
