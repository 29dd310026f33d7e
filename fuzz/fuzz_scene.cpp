// libFuzzer target: the scene parser (issue 8). Any input must either parse or be refused
// with InputError naming a field; a parsed scene must survive writing and reading back.
// Anything else (another exception, a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  soilfabric::Scene scene;
  try {
    scene = soilfabric::parseScene(text);
  } catch (const soilfabric::InputError&) {
    return 0;  // refused with a message: the expected outcome for bad input
  }
  // A scene that was accepted is written and read again without complaint.
  (void)soilfabric::parseScene(soilfabric::dumpScene(scene));
  return 0;
}
