// SPDX-License-Identifier: MIT
#include "Comparison.hpp"

namespace rfa::scenario
{

namespace
{

struct Operator {
	std::string_view text;
	Comparison comparison;
};

constexpr Operator kOperators[] = {
	{"<", Comparison::kLess},
	{"<=", Comparison::kLessEqual},
	{">", Comparison::kGreater},
	{">=", Comparison::kGreaterEqual},
	{"==", Comparison::kEqual},
	{"!=", Comparison::kNotEqual},
};

}  // namespace

std::optional<Comparison> parse_comparison(std::string_view text)
{
	for (const Operator &op : kOperators) {
		if (text == op.text) {
			return op.comparison;
		}
	}

	return std::nullopt;
}

const char *to_string(Comparison comparison)
{
	for (const Operator &op : kOperators) {
		if (op.comparison == comparison) {
			return op.text.data();
		}
	}

	return "?";
}

bool holds(double a, Comparison comparison, double b)
{
	switch (comparison) {
	case Comparison::kLess: return a < b;

	case Comparison::kLessEqual: return a <= b;

	case Comparison::kGreater: return a > b;

	case Comparison::kGreaterEqual: return a >= b;

	case Comparison::kEqual: return a == b;

	case Comparison::kNotEqual: return a != b;
	}

	return false;
}

}  // namespace rfa::scenario
