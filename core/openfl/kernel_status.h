#pragma once
// What a kernel's status buffer (kernel_abi.h) says, as the error the
// engine reports: a runaway loop or an overfull composition names the
// fablet, the phase and the first failing element.
#include <cstdint>
#include <span>
#include <string>

namespace openfab::openfl {

// `status` is the buffer's two words after the dispatch (flags, first
// element). Throws InputError naming the fablet when a flag is set.
void checkKernelStatus(const std::string& fablet, const std::string& phase, std::span<const std::uint32_t, 2> status,
                       std::uint32_t loopLimit);

}  // namespace openfab::openfl
