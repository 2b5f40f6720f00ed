#pragma once
// What a kernel reports as the error the engine gives: a runaway loop (its
// status buffer, kernel_abi.h) or an overfull composition (found by the
// runtime as it reads the amounts) names the fablet, the phase and the
// first failing element.
#include <cstdint>
#include <span>
#include <string>

namespace openfab::openfl {

// `status` is the buffer's two words after the dispatch (flags, first
// element). Throws InputError naming the fablet when a flag is set.
void checkKernelStatus(const std::string& fablet, const std::string& phase, std::span<const std::uint32_t, 2> status,
                       std::uint32_t loopLimit);

// Element `element` got more than abi::kMaxMixtureEntries materials.
[[noreturn]] void throwTooManyMaterials(const std::string& fablet, const std::string& phase, std::uint32_t element);

}  // namespace openfab::openfl
