// SPDX-License-Identifier: MIT
#include "SystemIdentity.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>

namespace rfa::logger
{

namespace
{

// FNV-1a, 64 bits: stable across hosts and compilers (std::hash is neither).
uint64_t fnv1a(std::string_view text, uint64_t hash)
{
	for (const char c : text) {
		hash ^= static_cast<uint8_t>(c);
		hash *= 0x100000001b3ULL;
	}

	return hash;
}

}  // namespace

std::string system_uuid(std::string_view board, std::string_view machine_id_path)
{
	std::string machine_id;
	std::ifstream file{std::string(machine_id_path)};

	if (!file || !std::getline(file, machine_id) || machine_id.empty()) {
		return std::string(32, '0');
	}

	const std::string text = machine_id + "/" + std::string(board);
	const uint64_t high = fnv1a(text, 0xcbf29ce484222325ULL);
	const uint64_t low = fnv1a(text, high ^ 0x9e3779b97f4a7c15ULL);
	char hex[33];
	std::snprintf(hex, sizeof(hex), "%016llx%016llx", static_cast<unsigned long long>(high), static_cast<unsigned long long>(low));
	return hex;
}

}  // namespace rfa::logger
