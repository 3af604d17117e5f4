// The image reader (imaging::read_image_header and read_image) on arbitrary bytes named .tif:
// photogonio's own TIFF reader, OpenCV or LibRaw behind it.
#include "fuzz_support.h"
#include "photogonio/imaging/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  const auto path = fuzz::write_input("image.tif", data, size);
  fuzz::expect_only_product_errors([&] {
    const auto h = imaging::read_image_header(path);
    // Decoding is bounded by the header's size; stay within what a fuzzer may allocate.
    if (static_cast<double>(h.width) * h.height * h.channels <= 1 << 24) (void)imaging::read_image(path);
  });
  return 0;
}
