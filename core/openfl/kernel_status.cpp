#include "core/openfl/kernel_status.h"

#include "core/common/error.h"
#include "core/openfl/kernel_abi.h"

namespace openfab::openfl {
namespace {

std::string elementWhere(const std::string& fablet, const std::string& phase, std::uint32_t element) {
  return "fablet " + fablet + ", " + phase + ", element " + std::to_string(element);
}

}  // namespace

void checkKernelStatus(const std::string& fablet, const std::string& phase, std::span<const std::uint32_t, 2> status,
                       std::uint32_t loopLimit) {
  const std::uint32_t flags = status[0];
  if (flags == 0) return;
  const std::string where = elementWhere(fablet, phase, status[1]);
  if (flags & abi::kStatusLoopBudgetExceeded)
    throw InputError(where, "a loop ran more than " + std::to_string(loopLimit) +
                                " iterations and was stopped (raise the loop limit if the fablet is meant to loop this much)");
  throw InputError(where, "unknown kernel status flags " + std::to_string(flags));
}

void throwTooManyMaterials(const std::string& fablet, const std::string& phase, std::uint32_t element) {
  throw InputError(elementWhere(fablet, phase, element),
                   "more than " + std::to_string(abi::kMaxMixtureEntries) + " materials in one voxel");
}

}  // namespace openfab::openfl
