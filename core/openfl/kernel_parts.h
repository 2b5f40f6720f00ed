#pragma once
// Pieces shared by the kernel generators (kernel_emitter, interval_emitter):
// the module header with resources and runtime, buffer declarations, and
// the (de)coding of record words.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/openfl/ast.h"
#include "core/openfl/glsl_text.h"
#include "core/openfl/kernel_abi.h"
#include "core/openfl/kernel_emitter.h"

namespace openfab::openfl {

enum class KernelFlavor : std::uint8_t { Surface, Volume, IntervalSurface };

// "12u": a word index literal.
std::string wordIndex(std::uint32_t v);
std::string decodeWord(ScalarKind k, const std::string& word);
std::string encodeScalar(ScalarKind k, const std::string& value);
// Statements fetching the `words`-word input record that starts at texel
// `firstTexel` of the usamplerBuffer `input` into uvec4 locals <local>0,
// <local>1, ... (the driver drops the fetches of unused words).
std::string fetchRecord(const std::string& input, const std::string& firstTexel, std::uint32_t words,
                        const std::string& local);
// `field` of a record fetched by fetchRecord into `local`, as a GLSL value.
std::string decodeField(const abi::RecordField& field, const std::string& local);
// Statements storing `value` into the record at `base`.
std::string encodeField(const abi::RecordField& field, const std::string& value, const std::string& buffer,
                        const std::string& base);

// Version, extensions, standard library includes, runtime prelude, the
// uniform block and (for kernels that sample) texture sampling.
void commonHeader(GlslText& out, const FabletDecl& fablet, const KernelOptions& options, KernelFlavor flavor,
                  const std::vector<abi::Binding>& bindings);
// The phase function's arguments in varying order: `attributes` for the
// attributes handle, `v_<name>` for each out varying (whose declaration
// `outLocal` gives, appended to `declarations`), `input(p)` for the rest.
std::string phaseArguments(const PhaseDecl& phase, const std::string& attributes,
                           const std::function<std::string(const Param&)>& outLocal,
                           const std::function<std::string(const Param&)>& input, std::string& declarations);
std::string storageBuffer(const std::vector<abi::Binding>& bindings, abi::BindingRole role, const std::string& access,
                          const std::string& blockName, const std::string& member);
// The declaration of `role`'s per-element input as the usamplerBuffer `name`.
std::string texelInput(const std::vector<abi::Binding>& bindings, abi::BindingRole role, const std::string& name);

}  // namespace openfab::openfl
