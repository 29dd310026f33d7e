// libFuzzer target: the HDF5 result reader (issue 8). The input bytes are written to a
// file and read as a result file: a corrupt file must be refused with Error, never crash
// or hang the reader. Start from the corpus of real files (fuzz/corpus/result_file).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "io/result_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // /dev/shm keeps the file in memory; one file per process (libFuzzer may fork jobs).
  static const std::string path = "/dev/shm/soilfabric-fuzz-" + std::to_string(getpid()) + ".h5";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    (void)soilfabric::readResultFile(path);
  } catch (const soilfabric::Error&) {
    // refused with a message: the expected outcome for a corrupt file
  }
  std::remove(path.c_str());
  return 0;
}
