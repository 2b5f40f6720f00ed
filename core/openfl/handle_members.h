#pragma once
// Methods and attributes of OpenFL's handle types: texture sampling,
// material composition, and the per-point attributes the pipeline supplies
// to each phase.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/openfl/types.h"

namespace openfab::openfl {

struct HandleMethod {
  HandleKind receiver;
  std::string_view name;
  Type result;
  std::vector<Type> parameters;
  bool mutatesReceiver;   // needs an assignable receiver (mc.Set on a variable)
  std::string_view glsl;  // GLSL function: standard library or generated prelude
  int sampledChannels;    // textures: 1..4; 0 otherwise
};

// Every overload of `name` on `receiver`, empty when there is none.
std::vector<const HandleMethod*> handleMethods(HandleKind receiver, std::string_view name);
// "Sample1, Sample2, ..." for messages.
std::string handleMethodNames(HandleKind receiver);

struct HandleAttribute {
  HandleKind owner;
  std::string_view name;
  Type type;
};

const HandleAttribute* handleAttribute(HandleKind owner, std::string_view name);
const std::vector<HandleAttribute>& handleAttributes(HandleKind owner);

}  // namespace openfab::openfl
