// libFuzzer target for the frame files' readers: intrinsics and stereo YAML
// (cv::FileStorage, then our key checks) and the image size checks before
// decoding. Any bytes give a value or an InputError, never a crash, a huge
// allocation or an OpenCV exception escaping. The first byte picks the reader.
#include <opencv2/core/utils/logger.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "algorithms/core/error.h"
#include "algorithms/vision/frame_io.h"

// OpenCV's decoders log a warning for every bad header: keep the fuzzer's output readable.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        wb::vision::parseIntrinsics(bytes, "fuzz.yaml");
        break;
      case 1:
        wb::vision::parseStereo(bytes, "stereo.yaml");
        break;
      default:
        wb::vision::decodeImage(bytes, "fuzz.png");
        break;
    }
  } catch (const wb::InputError&) {
  }
  return 0;
}
