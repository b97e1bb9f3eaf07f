// libFuzzer target for seam model libraries (`match --models`, issue 18).
#include <cstddef>
#include <cstdint>
#include <string>

#include "algorithms/core/error.h"
#include "algorithms/planning/seam_model_library.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const wb::SeamModelLibrary lib = wb::parseSeamModelLibrary(text, "fuzz_models.json");
    for (const auto& m : lib.models) (void)wb::seamModelPoses(m);
  } catch (const wb::InputError&) {
  }
  return 0;
}
