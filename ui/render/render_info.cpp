#include "render_info.hpp"

#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkVersion.h>

namespace soilfabric::render {

std::string vtkVersion() { return vtkVersion::GetVTKVersion(); }

std::string rendererClassName() {
  vtkNew<vtkRenderer> renderer;
  return renderer->GetClassName();
}

}  // namespace soilfabric::render
