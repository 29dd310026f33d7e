#include "image.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <filesystem>

#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace soilfabric::render {

void writePng(const std::string& path, const Image& image) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  // VTK images start at the bottom row.
  auto* out = static_cast<std::uint8_t*>(data->GetScalarPointer());
  const std::size_t row = 3 * static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y)
    std::copy_n(image.pixel(0, image.height - 1 - y), row, out + y * row);

  AtomicFileWrite write(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(write.tempPath().c_str());
  writer->SetInputData(data);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(write.tempPath()))
    throw Error("cannot write the picture " + path);
  write.commit();
}

Image readPng(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError::field("png", path, "must be an existing PNG file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) throw InputError::field("png", path, "is not a PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int components = data->GetNumberOfScalarComponents();
  if (data->GetScalarType() != VTK_UNSIGNED_CHAR || components < 3)
    throw InputError::field("png", path, "must be an 8-bit RGB or RGBA PNG");
  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(3 * static_cast<std::size_t>(dims[0]) * dims[1]);
  const auto* in = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* src =
          in + components * (static_cast<std::size_t>(image.height - 1 - y) * image.width + x);
      std::copy_n(src, 3, image.pixel(x, y));
    }
  }
  return image;
}

}  // namespace soilfabric::render
