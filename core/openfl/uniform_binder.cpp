#include "core/openfl/uniform_binder.h"

#include <cstring>

#include "core/common/error.h"
#include "core/openfl/types.h"

namespace openfab::openfl {
namespace {

using nlohmann::json;

struct Packer {
  std::vector<std::uint8_t>& bytes;
  const MaterialSlotOf& materialSlot;

  void put(std::uint32_t offset, const void* value) {
    if (offset + 4 > bytes.size()) throw std::logic_error("uniform offset outside the uniform buffer");
    std::memcpy(bytes.data() + offset, value, 4);
  }

  void scalar(ScalarKind kind, std::uint32_t offset, const json& v, const std::string& where) {
    if (kind == ScalarKind::Bool) {
      if (!v.is_boolean()) throw InputError(where, "expects true or false, got " + v.dump());
      std::uint32_t b = v.get<bool>() ? 1 : 0;
      return put(offset, &b);
    }
    if (!v.is_number()) throw InputError(where, "expects a number, got " + v.dump());
    if (kind == ScalarKind::Float) {
      float f = v.get<float>();
      return put(offset, &f);
    }
    if (!v.is_number_integer()) throw InputError(where, "expects an integer, got " + v.dump());
    if (kind == ScalarKind::Uint && v.get<long long>() < 0) throw InputError(where, "expects an unsigned integer, got " + v.dump());
    std::int32_t i = static_cast<std::int32_t>(v.get<long long>());
    put(offset, &i);
  }

  void numeric(const Type& t, std::uint32_t offset, const json& v, const std::string& where) {
    if (t.isScalar()) return scalar(t.scalarKind(), offset, v, where);
    std::size_t count = static_cast<std::size_t>(t.isMatrix() ? t.cols() : t.rows());
    if (!v.is_array() || v.size() != count)
      throw InputError(where, "expects " + t.name() + " (" + std::to_string(count) + (t.isMatrix() ? " columns" : " numbers") + "), got " + v.dump());
    for (std::size_t i = 0; i < count; ++i) {
      if (t.isMatrix()) numeric(t.componentType(), offset + 16 * static_cast<std::uint32_t>(i), v[i], where + " column " + std::to_string(i));
      else scalar(t.scalarKind(), offset + 4 * static_cast<std::uint32_t>(i), v[i], where);
    }
  }

  // One value of OpenFL type `name` (with struct `fields` from reflection).
  void value(const std::string& name, const json& fields, std::uint32_t offset, const json& v, const std::string& where) {
    if (name == "Material") {
      if (!v.is_string()) throw InputError(where, "expects a printer material name, got " + v.dump());
      std::optional<int> slot = materialSlot(v.get<std::string>());
      if (!slot) throw InputError(where, "'" + v.get<std::string>() + "' is not a material of the printer");
      std::uint32_t s = static_cast<std::uint32_t>(*slot);
      return put(offset, &s);
    }
    if (std::optional<Type> t = builtinTypeNamed(name); t && t->isNumeric()) return numeric(*t, offset, v, where);
    if (!fields.is_array()) throw InputError(where, "a " + name + " cannot be bound from the fab world");
    if (!v.is_object()) throw InputError(where, "expects an object with the fields of " + name + ", got " + v.dump());
    for (const json& f : fields) {
      const std::string field = f["name"];
      if (!v.contains(field)) throw InputError(where, "field '" + field + "' is not bound");
      value(f["type"], f.value("fields", json()), offset + f["offset"].get<std::uint32_t>(), v[field], where + "." + field);
    }
    for (const auto& [key, unused] : v.items()) {
      bool known = false;
      for (const json& f : fields) known = known || f["name"] == key;
      if (!known) throw InputError(where, name + " has no field '" + key + "'");
    }
  }
};

}  // namespace

std::vector<std::uint8_t> packUniforms(const json& reflection, const json& values, const MaterialSlotOf& materialSlot) {
  const std::string fablet = reflection.at("fablet");
  std::vector<std::uint8_t> bytes(reflection.at("uniform_buffer_size").get<std::size_t>(), 0);
  Packer packer{bytes, materialSlot};
  if (!values.is_object()) throw InputError("fablet " + fablet, "uniform values must be an object of name: value");
  for (const json& u : reflection.at("uniforms")) {
    const std::string name = u["name"];
    if (u["kind"] == "texture2d" || u["kind"] == "texture3d") continue;
    std::string where = "fablet " + fablet + ", uniform '" + name + "'";
    if (!values.contains(name)) throw InputError(where, "is not bound; give it a value in the object's fablet binding");
    std::string type = u["type"];
    std::uint32_t offset = u["offset"];
    const json& v = values[name];
    if (std::size_t bracket = type.find('['); bracket != std::string::npos) {
      std::size_t count = std::stoul(type.substr(bracket + 1));
      if (type.find('[', bracket + 1) != std::string::npos) throw InputError(where, "arrays of arrays cannot be bound from the fab world");
      if (!v.is_array() || v.size() != count)
        throw InputError(where, "expects " + std::to_string(count) + " elements, got " + v.dump());
      for (std::size_t i = 0; i < count; ++i)
        packer.value(type.substr(0, bracket), u.value("fields", json()), offset + static_cast<std::uint32_t>(i) * u["array_stride"].get<std::uint32_t>(),
                     v[i], where + "[" + std::to_string(i) + "]");
    } else {
      packer.value(type, u.value("fields", json()), offset, v, where);
    }
  }
  for (const auto& [key, unused] : values.items()) {
    bool known = false;
    for (const json& u : reflection.at("uniforms")) known = known || (u["name"] == key && u["kind"] != "texture2d" && u["kind"] != "texture3d");
    if (!known) throw InputError("fablet " + fablet + ", uniform '" + key + "'", "the fablet has no such (non-texture) uniform");
  }
  return bytes;
}

}  // namespace openfab::openfl
