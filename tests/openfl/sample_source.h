#pragma once
// The text of a sample fablet from samples/fablets, for tests.
#include <fstream>
#include <sstream>
#include <string>

namespace openfab::openfl {

inline std::string readSample(const std::string& name) {
  std::ifstream in(std::string(OPENFAB_SAMPLES) + "/fablets/" + name, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace openfab::openfl
